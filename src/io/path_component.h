// Names used as one component of a path (scenario.name is the default output folder out/NAME):
// they must not climb out of their folder, hide, or carry characters a terminal or a shell would
// misread.
#ifndef STRATOSAT_IO_PATH_COMPONENT_H_
#define STRATOSAT_IO_PATH_COMPONENT_H_

#include <string>

namespace stratosat {

// the longest accepted name [bytes]: room under NAME_MAX = 255 for derived names
inline constexpr size_t kMaxPathComponent = 100;

// what an accepted name is, for InputError's "accepted" part
inline constexpr const char* kPathComponentAccepted =
    "one folder name of 1 to 100 bytes of UTF-8: no '/', '\\', control or bidirectional "
    "characters, not \".\" or \"..\", not starting with '.', '-', '~' or a space, not ending with "
    "a "
    "space, e.g. paper_orbit_change";

// "" when name is one safe path component, else what is wrong with it
std::string PathComponentProblem(const std::string& name);

}  // namespace stratosat

#endif  // STRATOSAT_IO_PATH_COMPONENT_H_
