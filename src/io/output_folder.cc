#include "io/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_error.h"

namespace stratosat {

namespace {

// the process id the lock file holds, or "" (being written, or not ours)
std::string LockOwner(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos ? s : "";
}

bool SameFile(int fd, const std::string& path) {
  struct stat a, b;
  return fstat(fd, &a) == 0 && lstat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir)
    : dir_(dir), lock_path_((std::filesystem::path(dir) / kLockName).string()) {
  created_ = EnsureDirectory(dir);
  try {
    Lock();
  } catch (...) {
    RemoveEmptyFolders(created_);
    throw;
  }
}

void OutputFolder::Lock() {
  // the owner removes the lock file before it unlocks: a file that is locked but no longer (or
  // not yet again) at the path was another run's; open it anew
  for (int attempt = 0; attempt < 100; ++attempt) {
    // O_NONBLOCK: a FIFO in its place is not waited on; O_NOFOLLOW: a link is not followed
    const int fd =
        open(lock_path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
    if (fd < 0) {
      const int e = errno;
      if (e == ELOOP) {
        throw InputError(lock_path_, "", "is a symbolic link", "remove it: it is the run's lock");
      }
      if (e == EISDIR) throw InputError(lock_path_, "", "is a folder", "remove it");
      struct stat ds;
      if (e == ENOENT && stat(dir_.c_str(), &ds) != 0 && errno == ENOENT) {
        // another run created the folder, was refused and removed it again just now: make it anew
        const std::vector<std::string> more = EnsureDirectory(dir_);
        created_.insert(created_.end(), more.begin(), more.end());
        continue;
      }
      if (e == EACCES || e == EPERM || e == EROFS) {
        throw InputError(dir_, "", "the output folder is not writable: " + std::string(strerror(e)),
                         "a folder you can write to");
      }
      ThrowCreateError(lock_path_, dir_, e);
    }
    // only a lock file of ours is taken over: a regular file with one name, empty or holding a
    // process id. Anything else there is not ours to truncate or remove (a user's file, a hard
    // link to another file, a device node, a FIFO)
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1 || st.st_size > 32 ||
        (st.st_size > 0 && LockOwner(fd).empty())) {
      const std::string what = !S_ISREG(st.st_mode) ? "is not a regular file"
                               : st.st_nlink != 1   ? "has other names (hard links)"
                                                    : "holds data other than a process id";
      close(fd);
      throw InputError(lock_path_, "", what + "; it is not a stratosat lock file and is left alone",
                       "move it away: stratosat keeps its lock there while a run writes");
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        const std::string pid = LockOwner(fd);
        close(fd);
        throw InputError(dir_, "",
                         "another stratosat run " +
                             (pid.empty() ? std::string("") : "(process " + pid + ") ") +
                             "is writing into this folder",
                         "a folder no other run is using; or wait until that run has ended");
      }
      close(fd);
      throw OutputError(dir_, "cannot lock " + lock_path_ + ": " + strerror(e));
    }
    if (!SameFile(fd, lock_path_)) {
      close(fd);
      continue;
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // the process id is only for the message of a second run; the lock holds without it
    }
    lock_fd_ = fd;
    return;
  }
  throw OutputError(dir_, "cannot lock " + lock_path_ + ": it keeps being replaced");
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) {
    unlink(lock_path_.c_str());
    close(lock_fd_);
  }
  // a folder this run created and left empty (it was refused, or wrote nothing) goes again
  RemoveEmptyFolders(created_);
}

std::string OutputFolder::Path(const std::string& name) const {
  return (std::filesystem::path(dir_) / name).string();
}

}  // namespace stratosat
