// Errors caused by the user's input (files, keys, values, command line).
//
// Every message has the form "FILE: KEY: what is wrong (accepted: ...)" so a user can find and fix
// the offending value without reading the code. The CLI maps InputError to exit code 2.
#ifndef STRATOSAT_IO_INPUT_ERROR_H_
#define STRATOSAT_IO_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace stratosat {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // builds "file: key: problem (accepted: accepted)"; empty key or accepted parts are left out
  InputError(const std::string& file, const std::string& key, const std::string& problem,
             const std::string& accepted = "")
      : std::runtime_error(Format(file, key, problem, accepted)) {}

  static std::string Format(const std::string& file, const std::string& key,
                            const std::string& problem, const std::string& accepted) {
    std::string s = file;
    if (!key.empty()) s += ": " + key;
    s += ": " + problem;
    if (!accepted.empty()) s += " (accepted: " + accepted + ")";
    return s;
  }
};

}  // namespace stratosat

#endif  // STRATOSAT_IO_INPUT_ERROR_H_
