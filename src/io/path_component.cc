#include "io/path_component.h"

#include <cstdio>

namespace stratosat {

std::string PathComponentProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxPathComponent) {
    return "is " + std::to_string(name.size()) + " bytes long";
  }
  if (name == "." || name == "..") return "\"" + name + "\" is not a folder name";
  for (const char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '/' || c == '\\') return std::string("contains '") + c + "'";
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", u);
      return std::string("contains the control character ") + hex;
    }
  }
  // a leading '.' hides the folder; a space at either end is invisible in listings and messages
  if (name.front() == '.') return "starts with '.'";
  if (name.front() == ' ') return "starts with a space";
  if (name.back() == ' ') return "ends with a space";
  return "";
}

}  // namespace stratosat
