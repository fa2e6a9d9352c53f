// Compiling MJCF into an mjModel (from a file, or from text in memory through MuJoCo's virtual
// file system), owned by a unique_ptr.
#ifndef STRATOSAT_MUJOCO_MJCF_LOAD_H_
#define STRATOSAT_MUJOCO_MJCF_LOAD_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace stratosat {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compile the MJCF file at path / the MJCF text xml. Throw InputError(source, "", "MuJoCo could
// not load the model: " + MuJoCo's message) when MuJoCo refuses it (source is path for a file).
// A path that is a folder, a device or a FIFO is refused before MuJoCo opens it (InputError
// "is a folder, not a file" / "is not a regular file"), and so is empty text.
// A file's references are checked first (mjcf_references.h: no FIFO or device for MuJoCo to wait
// on).
ModelPtr LoadMjcfFile(const std::string& path);
ModelPtr LoadMjcfText(const std::string& xml, const std::string& source);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_MJCF_LOAD_H_
