// A run's output folder, held for the whole run: created when missing and locked, so a second run
// into the same folder is refused at once instead of mixing its files with the first one's.
//
// The lock is flock(LOCK_EX) on DIR/.stratosat.lock, which holds the owner's process id (named in
// the refusal). It is released when the process ends, however it ends; the file is removed by its
// owner at the end of the run (a run that was killed leaves it behind, harmlessly: the next run
// takes it over). Only a file that can be ours is taken over: a regular file with one name, empty
// or holding a process id; anything else at that name (a user's file, a hard link, a FIFO, a
// device node) is refused and left untouched.
//
// Folders it created are removed again at the end when the run left them empty (a run refused
// after the folder was made leaves nothing behind).
#ifndef STRATOSAT_IO_OUTPUT_FOLDER_H_
#define STRATOSAT_IO_OUTPUT_FOLDER_H_

#include <string>
#include <vector>

namespace stratosat {

class OutputFolder {
 public:
  static constexpr const char* kLockName = ".stratosat.lock";

  // creates dir (and parents) when missing, then locks it. Throws InputError: not a folder, cannot
  // be created, not writable, a foreign file at the lock's name, or locked by another process
  // (named by its id); OutputError for the system's failures (no space, I/O error)
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  // dir/name
  std::string Path(const std::string& name) const;

 private:
  void Lock();

  std::string dir_, lock_path_;
  std::vector<std::string> created_;  // the folders EnsureDirectory created, outermost first
  int lock_fd_ = -1;
};

}  // namespace stratosat

#endif  // STRATOSAT_IO_OUTPUT_FOLDER_H_
