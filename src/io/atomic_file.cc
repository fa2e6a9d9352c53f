#include "io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/fs.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "io/input_error.h"
#include "io/output_error.h"

namespace stratosat {

namespace {

constexpr char kTempMarker[] = ".stratosat-tmp-";
constexpr size_t kRandomChars = 6;
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

std::string Errno(int e) { return std::strerror(e); }

// 6 random letters or digits: 62^6 = 5.7e10 names, drawn from a generator per thread seeded from
// the system's entropy, the process, the thread and the clock; seeded again in a forked child,
// which would otherwise draw its parent's names
uint64_t Seed() {
  uint64_t seed = static_cast<uint64_t>(getpid()) << 32;
  seed ^= static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  seed ^= std::hash<std::thread::id>()(std::this_thread::get_id());
  try {
    std::random_device rd;
    seed ^= (static_cast<uint64_t>(rd()) << 32) ^ rd();
  } catch (const std::exception&) {
    // no entropy source: the pid, thread and clock still make the names differ
  }
  return seed;
}

std::string RandomSuffix() {
  thread_local std::mt19937_64 rng(Seed());
  thread_local pid_t owner = getpid();
  if (owner != getpid()) {
    owner = getpid();
    rng.seed(Seed());
  }
  std::string s;
  for (size_t i = 0; i < kRandomChars; ++i) s += kAlphabet[rng() % (sizeof kAlphabet - 1)];
  return s;
}

// the file name of path with its folder part kept as given: "a/b.csv" -> "a/" + name
std::string Sibling(const std::string& path, const std::string& name) {
  const std::filesystem::path p(path);
  return p.has_parent_path() ? (p.parent_path() / name).string() : name;
}

bool SameFile(int fd, const std::string& path) {
  struct stat a, b;
  return fstat(fd, &a) == 0 && lstat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

std::string KindName(mode_t m) {
  if (S_ISCHR(m)) return "character device";
  if (S_ISBLK(m)) return "block device";
  if (S_ISFIFO(m)) return "FIFO";
  if (S_ISSOCK(m)) return "socket";
  return "special file";
}

}  // namespace

// an error of creating a file in dir for target: the user's (exit 2) or the system's (exit 5)
void ThrowCreateError(const std::string& target, const std::string& dir, int e) {
  switch (e) {
    case ENOENT: {
      struct stat st;
      if (stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        // the folder is there but takes no new file (procfs, sysfs)
        throw InputError(target, "",
                         "no file can be created in the folder " + dir + ": " + Errno(e),
                         "a folder you can write to");
      }
      throw InputError(target, "", "the folder " + dir + " does not exist",
                       "a path in an existing folder");
    }
    case ENOTDIR:
      throw InputError(target, "", dir + " is not a folder", "a path in an existing folder");
    case EACCES:
    case EPERM:
    case EROFS:
      throw InputError(target, "", "the folder " + dir + " is not writable: " + Errno(e),
                       "a folder you can write to");
    case ENAMETOOLONG:
      throw InputError(target, "", "the name is too long: " + Errno(e));
    case ELOOP:
      throw InputError(target, "", "a symbolic link in the way: " + Errno(e),
                       "a path without links in place of files");
    default:
      throw OutputError(target, "cannot create a file in " + dir + ": " + Errno(e));
  }
}

namespace {

// true when the regular file at path is immutable or append-only (chattr +i, +a): no rename can
// replace it, so an output of that name is refused before the work instead of failing after it
bool Unreplaceable(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return false;
  int flags = 0;
  const bool stuck =
      ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0 && (flags & (FS_IMMUTABLE_FL | FS_APPEND_FL)) != 0;
  close(fd);
  return stuck;
}

void FsyncFolder(const std::string& dir) {
  // makes the rename durable; best effort (some file systems refuse to sync a folder)
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  if (fsync(fd) != 0) {
    // the rename itself succeeded; a folder that cannot be synced is not an error of the output
  }
  close(fd);
}

}  // namespace

std::string ParentFolder(const std::string& path) {
  const std::filesystem::path p = std::filesystem::path(path).parent_path();
  return p.empty() ? "." : p.string();
}

TargetKind CheckOutputTarget(const std::string& path, WriteThrough wt) {
  if (path.empty()) throw InputError("output path", "", "is empty", "a file name");
  const std::filesystem::path p(path);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw InputError(path, "", "names a folder, not a file", "a file name");
  }
  struct stat st;
  if (lstat(path.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      // a link to a character device or a FIFO (/dev/stdout, /dev/fd/1, /proc/self/fd/2) is
      // written through where devices are: the link stays, and no file behind it is modified
      struct stat target;
      const bool reaches = stat(path.c_str(), &target) == 0;
      const bool loop = !reaches && errno == ELOOP;
      if (reaches && wt == WriteThrough::kAllow &&
          (S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode))) {
        return TargetKind::kDevice;
      }
      const std::string to = loop                      ? "in a loop of links"
                             : !reaches                ? "to nothing"
                             : S_ISREG(target.st_mode) ? "to a file"
                             : S_ISDIR(target.st_mode) ? "to a folder"
                                                       : "";
      throw InputError(path, "",
                       "is a symbolic link" + (to.empty() ? "" : " " + to) +
                           "; an output never replaces a link or writes to a file through one",
                       wt == WriteThrough::kAllow
                           ? "a regular file or a new name; a link to a character device or a "
                             "FIFO is written through"
                           : "a regular file or a new name");
    }
    if (S_ISDIR(st.st_mode)) throw InputError(path, "", "is a folder", "a file name");
    if (S_ISREG(st.st_mode)) {
      if (Unreplaceable(path)) {
        throw InputError(path, "",
                         "is immutable or append-only (chattr +i or +a): it cannot be "
                         "replaced",
                         "a file that can be replaced, or a new name");
      }
      return TargetKind::kRegular;
    }
    const bool device = S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode);
    if (device && wt == WriteThrough::kAllow) return TargetKind::kDevice;
    throw InputError(path, "", "is a " + KindName(st.st_mode) + ", not a regular file",
                     wt == WriteThrough::kAllow
                         ? "a regular file or a new name; a character device or a FIFO is "
                           "written through"
                         : "a regular file or a new name");
  }
  const int e = errno;
  const std::string dir = ParentFolder(path);
  if (e == ENOENT) {
    struct stat ds;
    if (stat(dir.c_str(), &ds) != 0) {
      if (errno == ENOENT) ThrowCreateError(path, dir, ENOENT);
      if (errno == ENOTDIR) ThrowCreateError(path, dir, ENOTDIR);
      throw InputError(path, "", "the folder " + dir + " cannot be reached: " + Errno(errno));
    }
    if (!S_ISDIR(ds.st_mode)) ThrowCreateError(path, dir, ENOTDIR);
    return TargetKind::kAbsent;
  }
  if (e == ENOTDIR) ThrowCreateError(path, dir, ENOTDIR);
  if (e == ENAMETOOLONG) ThrowCreateError(path, dir, ENAMETOOLONG);
  throw InputError(path, "", "cannot be reached: " + Errno(e));
}

void CheckNotAnInput(const std::string& output, const std::string& input, const std::string& role) {
  if (output.empty() || input.empty()) return;
  struct stat o, i;
  // the output's own entry (a link is refused elsewhere), the input wherever it leads
  if (lstat(output.c_str(), &o) != 0 || stat(input.c_str(), &i) != 0) return;
  if (o.st_dev == i.st_dev && o.st_ino == i.st_ino && S_ISREG(o.st_mode)) {
    throw InputError(output, "",
                     "is " + role + " (" + input + "); an output never replaces an input",
                     "another name for the output");
  }
}

std::string TempPrefix(const std::string& target) {
  // at most 200 bytes of the name, so the temporary name stays below NAME_MAX = 255 bytes
  const std::string name = std::filesystem::path(target).filename().string();
  return "." + name.substr(0, 200) + kTempMarker;
}

std::vector<std::string> RemoveStaleTemps(const std::string& target) {
  std::vector<std::string> removed;
  const std::string prefix = TempPrefix(target);
  DIR* d = opendir(ParentFolder(target).c_str());
  if (d == nullptr) return removed;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() != prefix.size() + kRandomChars ||
        name.compare(0, prefix.size(), prefix) != 0 ||
        name.find_first_not_of(kAlphabet, prefix.size()) != std::string::npos) {
      continue;
    }
    const std::string p = Sibling(target, name);
    struct stat st;
    if (lstat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    const int fd = open(p.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) continue;
    // a free lock: its writer is gone. Still locked while unlinking, so a writer that created
    // this very file a moment ago sees the lock taken and picks another name (TempFile)
    if (flock(fd, LOCK_EX | LOCK_NB) == 0 && SameFile(fd, p) && unlink(p.c_str()) == 0) {
      removed.push_back(p);
    }
    close(fd);
  }
  closedir(d);
  return removed;
}

TempFile::TempFile(const std::string& target) {
  stale_removed_ = RemoveStaleTemps(target);
  const std::string dir = ParentFolder(target);
  const std::string prefix = Sibling(target, TempPrefix(target));
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string p = prefix + RandomSuffix();
    const int fd = open(p.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      const int e = errno;
      if (e == EEXIST || e == EINTR) continue;  // taken (by anyone): another name
      ThrowCreateError(target, dir, e);
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        // a cleaner (RemoveStaleTemps) holds this new file and removes it: another name
        close(fd);
        continue;
      }
      // no locks on this file system: the file stays unlocked (and no cleaner can take it)
    } else if (!SameFile(fd, p)) {
      close(fd);  // removed by a cleaner between the open and the lock
      continue;
    }
    path_ = p;
    fd_ = fd;
    return;
  }
  throw OutputError(target, "cannot create a temporary file in " + dir + ": 100 names were taken");
}

TempFile::~TempFile() { Remove(); }

void TempFile::Remove() {
  if (!path_.empty()) unlink(path_.c_str());
  if (fd_ >= 0) close(fd_);
  path_.clear();
  fd_ = -1;
}

void TempFile::RenameTo(const std::string& target) {
  if (path_.empty()) throw std::logic_error("TempFile::RenameTo: no file");
  // checked again just before: the target may have become a link or a folder since the start
  CheckOutputTarget(target, WriteThrough::kRefuse);
  if (std::rename(path_.c_str(), target.c_str()) != 0) {
    const int e = errno;
    throw OutputError(target, "could not rename " + path_ + " to it: " + Errno(e));
  }
  FsyncFolder(ParentFolder(target));
  close(fd_);
  fd_ = -1;
  path_.clear();
}

AtomicFile::AtomicFile(const std::string& path, WriteThrough wt) : path_(path) {
  if (CheckOutputTarget(path, wt) == TargetKind::kDevice) {
    // O_NONBLOCK: a FIFO without a reader fails at once (ENXIO) instead of waiting forever
    // no O_NOFOLLOW: a link to a device is written through (the device is checked below)
    fd_ = open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (fd_ < 0) {
      const int e = errno;
      struct stat dev;
      const bool fifo = stat(path.c_str(), &dev) == 0 && S_ISFIFO(dev.st_mode);
      if (e == ENXIO && fifo) {
        throw InputError(path, "", "is a FIFO that no program reads",
                         "a FIFO with a reader, a character device, a regular file or a new name");
      }
      if (e == ENXIO || e == ENODEV) {
        // a device with nothing behind it: /dev/tty without a controlling terminal
        throw InputError(path, "", "is a device that cannot be opened: " + Errno(e),
                         "a device that is there, a regular file or a new name");
      }
      if (e == EACCES || e == EPERM || e == EROFS) {
        throw InputError(path, "", "cannot be opened for writing: " + Errno(e));
      }
      throw OutputError(path, "cannot be opened for writing: " + Errno(e));
    }
    struct stat st;
    if (fstat(fd_, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
      close(fd_);
      throw InputError(path, "", "changed while it was being opened");
    }
    const int flags = fcntl(fd_, F_GETFL);
    if (flags >= 0) fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  } else {
    tmp_ = std::make_unique<TempFile>(path);
    fd_ = tmp_->fd();
  }
  buf_.reserve(2 * kBufferSize);
}

AtomicFile::~AtomicFile() {
  if (!tmp_ && fd_ >= 0) close(fd_);
  // tmp_ removes the temporary file unless it was renamed
}

const std::vector<std::string>& AtomicFile::stale_removed() const {
  static const std::vector<std::string> kNone;
  return tmp_ ? tmp_->stale_removed() : kNone;
}

bool AtomicFile::Reserve(uint64_t bytes) {
  if (!tmp_ || bytes == 0) return false;  // a device needs no space of ours
  // posix_fallocate returns the error (it does not set errno); it may emulate the reservation by
  // writing zeros, which is as good here
  reserved_ = posix_fallocate(fd_, 0, static_cast<off_t>(bytes)) == 0;
  return reserved_;
}

void AtomicFile::Write(std::string_view text) {
  if (failed()) throw OutputError(path_, error_);
  if (finished_) throw std::logic_error("AtomicFile::Write after Finish: " + path_);
  buf_.append(text.data(), text.size());
  ++pending_writes_;
  if (buf_.size() >= kBufferSize) Flush();
}

void AtomicFile::Flush() {
  size_t done = 0;
  while (done < buf_.size()) {
    const ssize_t n = ::write(fd_, buf_.data() + done, buf_.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;  // a signal arrived before anything was written
    } else {
      Fail(n < 0 ? errno : EIO, "could not be written");
    }
  }
  sha_.Update(buf_);
  bytes_ += buf_.size();
  writes_ += pending_writes_;
  pending_writes_ = 0;
  buf_.clear();
}

void AtomicFile::Fail(int err, const std::string& what) {
  error_ = what + ": " + Errno(err);
  buf_.clear();
  pending_writes_ = 0;
  // the temporary file cut back to the bytes of the whole writes before this one
  intact_ = tmp_ && ftruncate(fd_, static_cast<off_t>(bytes_)) == 0;
  throw OutputError(path_, error_);
}

void AtomicFile::Finish() {
  if (finished_) return;
  if (failed()) {
    if (!intact_ || fsync(fd_) != 0) {
      intact_ = false;
      throw OutputError(path_, error_);
    }
  } else {
    Flush();
    // the reserved space beyond what was written is given back
    if (reserved_ && ftruncate(fd_, static_cast<off_t>(bytes_)) != 0) {
      Fail(errno, "could not be cut to its size");
    }
    // fsync: data is on disk before the rename makes it visible, and a delayed write error (NFS,
    // quotas) is reported now
    if (tmp_ && fsync(fd_) != 0) Fail(errno, "could not be written to disk");
  }
  finished_ = true;
}

void AtomicFile::Commit() { CommitTo(path_); }

void AtomicFile::CommitAs(const std::string& path) {
  if (!tmp_) throw std::logic_error("AtomicFile::CommitAs on a file written through: " + path_);
  if (ParentFolder(path) != ParentFolder(path_)) {
    throw std::logic_error("AtomicFile::CommitAs to another folder: " + path);
  }
  CommitTo(path);
}

void AtomicFile::CommitTo(const std::string& target) {
  if (committed_) throw std::logic_error("AtomicFile: committed twice: " + path_);
  Finish();
  if (tmp_) tmp_->RenameTo(target);
  committed_ = true;
}

namespace {

[[noreturn]] void RefuseFolder(const std::string& dir, const std::string& problem,
                               const std::string& accepted = "") {
  throw InputError(dir, "", "cannot create output folder: " + problem, accepted);
}

}  // namespace

std::vector<std::string> EnsureDirectory(const std::string& dir) {
  struct stat st;
  if (stat(dir.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return {};
    RefuseFolder(
        dir,
        "a " + std::string(S_ISREG(st.st_mode) ? "file" : "special file") + " of that name exists",
        "a folder or a new name");
  }
  if (lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    RefuseFolder(
        dir, errno == ELOOP ? "it is a loop of symbolic links" : "it is a symbolic link to nothing",
        "a folder, a link to a folder, or a new name");
  }
  // one folder at a time, outermost first, so the ones created are known (a run that leaves
  // nothing in them removes them again: RemoveEmptyFolders) and each error names its folder
  std::vector<std::string> created;
  std::filesystem::path so_far;
  for (const std::filesystem::path& part : std::filesystem::path(dir)) {
    so_far /= part;
    const std::string f = so_far.string();
    if (part.empty() || part == "." || part == ".." || part == so_far.root_path()) continue;
    if (stat(f.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) RefuseFolder(dir, f + " is not a folder", "a path of folders");
      continue;
    }
    if (errno != ENOENT) {
      const int e = errno;
      if (e == ENOTDIR)
        RefuseFolder(dir, f + ": a part of it is not a folder", "a path of folders");
      if (e == ELOOP) RefuseFolder(dir, f + ": " + Errno(e));
      if (e == ENAMETOOLONG) RefuseFolder(dir, "the name is too long: " + Errno(e));
      RefuseFolder(dir, f + " cannot be reached: " + Errno(e));
    }
    if (lstat(f.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
      RefuseFolder(dir, f + " is a symbolic link to nothing",
                   "a folder, a link to a folder, or a new name");
    }
    if (mkdir(f.c_str(), 0777) != 0) {
      const int e = errno;
      if (e == EEXIST && stat(f.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) continue;  // a race
      RemoveEmptyFolders(created);
      const std::string parent = so_far.has_parent_path() ? so_far.parent_path().string() : ".";
      switch (e) {
        case EACCES:
        case EPERM:
        case EROFS:
          RefuseFolder(dir, "the folder " + parent + " is not writable: " + Errno(e),
                       "a folder you can write to");
        case ENOENT:  // procfs: the folder is there but takes no new folder
          RefuseFolder(dir, "no folder can be created in " + parent + ": " + Errno(e),
                       "a folder you can write to");
        case ENOTDIR:
          RefuseFolder(dir, parent + " is not a folder", "a path of folders");
        case ENAMETOOLONG:
          RefuseFolder(dir, "the name is too long: " + Errno(e));
        case EEXIST:
          RefuseFolder(dir, f + " exists and is not a folder", "a folder or a new name");
        default:  // no space, no inodes, quota, I/O error: the system's, not the user's
          throw OutputError(dir, "cannot create the folder " + f + ": " + Errno(e));
      }
    }
    created.push_back(f);
  }
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    RemoveEmptyFolders(created);
    RefuseFolder(dir, Errno(errno));
  }
  return created;
}

void RemoveEmptyFolders(const std::vector<std::string>& folders) {
  // innermost first; a folder that holds anything stays (rmdir refuses it), and so do its parents
  for (auto it = folders.rbegin(); it != folders.rend(); ++it) {
    if (rmdir(it->c_str()) != 0) return;
  }
}

}  // namespace stratosat
