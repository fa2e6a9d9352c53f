// An output file that appears only when complete: written to a temporary file in the same folder
// and renamed over the target by Commit(). Destroyed without Commit(), it leaves nothing behind, so
// an interrupted or failed run never leaves a half-written file under the final name.
#ifndef STRATOSAT_IO_ATOMIC_FILE_H_
#define STRATOSAT_IO_ATOMIC_FILE_H_

#include <fstream>
#include <string>

namespace stratosat {

class AtomicFile {
 public:
  // throws InputError naming the path when the folder cannot be written
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // flushes, checks for write errors and renames into place; throws InputError on failure
  void Commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// creates the folder (and parents) if needed; throws InputError when impossible
void EnsureDirectory(const std::string& dir);

}  // namespace stratosat

#endif  // STRATOSAT_IO_ATOMIC_FILE_H_
