// The files a user MJCF names, checked before MuJoCo's compiler opens them.
//
// MuJoCo 2.2.2 opens every file an MJCF names (<include file>, <mesh file>, <skin file>, <hfield
// file>, <texture file> and its cube faces fileright ... fileback) with a plain blocking open: a
// FIFO without a writer, or a terminal, makes it wait forever, and a device never ends. So every
// such name is resolved as the compiler may resolve it (absolute, or relative to the model's folder,
// directly or under the compiler's meshdir, texturedir or assetdir) and each existing candidate
// must be a regular file (or a folder, which MuJoCo reports itself). Included files are scanned the
// same way. Comments, processing instructions and CDATA are skipped; attribute values are read
// with XML's five predefined entities. Anything else about the files (missing, unreadable, not a
// mesh) is left to MuJoCo, which reports it.
#ifndef STRATOSAT_MUJOCO_MJCF_REFERENCES_H_
#define STRATOSAT_MUJOCO_MJCF_REFERENCES_H_

#include <string>
#include <vector>

namespace stratosat {

// one file name found in an MJCF text
struct MjcfReference {
  std::string element;    // "include", "mesh", "texture", ...
  std::string attribute;  // "file", "fileright", ...
  std::string value;      // as written (entities replaced)
};

// the file names and the folders (meshdir, texturedir, assetdir) an MJCF text gives
struct MjcfReferences {
  std::vector<MjcfReference> files;
  std::vector<std::string> dirs;
};

MjcfReferences FindMjcfReferences(const std::string& xml);

// Throws InputError "mjcf_path: <element> file "X": names P, a FIFO: ..." for a name that resolves
// to anything but a regular file or a folder, in mjcf_path or in a file it includes (up to 20
// levels deep).
void CheckMjcfReferences(const std::string& mjcf_path);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_MJCF_REFERENCES_H_
