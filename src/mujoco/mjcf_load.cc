#include "mujoco/mjcf_load.h"

#include <climits>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "io/input_error.h"
#include "mujoco/mjcf_references.h"

namespace stratosat {

namespace {

ModelPtr Checked(mjModel* m, const std::string& source, const char* err) {
  if (!m) throw InputError(source, "", std::string("MuJoCo could not load the model: ") + err);
  return ModelPtr(m);
}

}  // namespace

ModelPtr LoadMjcfFile(const std::string& path) {
  // MuJoCo would open a FIFO and wait for a writer forever, and read a device or a folder as an
  // odd file: only regular files are passed on (a missing one gets MuJoCo's message)
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) throw InputError(path, "", "is a folder, not a file");
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw InputError(path, "", "is not a regular file", "an MJCF (XML) file");
  }
  CheckMjcfReferences(path);  // nor for the files it names (include, mesh, texture, ...)
  char err[1024] = "";
  return Checked(mj_loadXML(path.c_str(), nullptr, err, sizeof err), path, err);
}

ModelPtr LoadMjcfText(const std::string& xml, const std::string& source) {
  // mj_makeEmptyFileVFS calls mju_error for a size <= 0 (an internal error, not the user's), and
  // its size is an int
  if (xml.empty()) {
    throw InputError(source, "", "MuJoCo could not load the model: the MJCF text is empty");
  }
  if (xml.size() > static_cast<size_t>(INT_MAX)) {
    throw InputError(source, "", "MuJoCo could not load the model: the MJCF text is too large");
  }
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "stratosat_generated.xml";
  char err[1024] = "";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(source, "", "MuJoCo could not hold the model text in its file system");
  }
  const int file = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  mjModel* m = mj_loadXML(name, &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  return Checked(m, source, err);
}

}  // namespace stratosat
