#include "mujoco/mjcf_load.h"

#include <cstring>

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
  CheckMjcfReferences(path);  // no FIFO or device for the compiler to block on
  char err[1024] = "";
  return Checked(mj_loadXML(path.c_str(), nullptr, err, sizeof err), path, err);
}

ModelPtr LoadMjcfText(const std::string& xml, const std::string& source) {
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
