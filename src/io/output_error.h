// Errors of writing an output (a full disk, a file-size limit, an I/O error, ffmpeg failing): the
// input was fine but a result could not be written. The CLI maps OutputError to exit code 5.
//
// The message has the form "PATH: what failed: the system's reason", e.g.
// "out/run/timeseries.csv: could not be written: No space left on device".
#ifndef STRATOSAT_IO_OUTPUT_ERROR_H_
#define STRATOSAT_IO_OUTPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace stratosat {

class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem) {}
};

}  // namespace stratosat

#endif  // STRATOSAT_IO_OUTPUT_ERROR_H_
