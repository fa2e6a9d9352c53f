// Output files that are never seen half-written, never replace what they must not, and report a
// write error at the write that fails.
//
// The rules for an output path P (every output of the program follows them):
//  - P a symbolic link: refused (InputError): a link is never replaced, and no file is written
//    through one. With WriteThrough::kAllow a link to a character device or FIFO (/dev/stdout,
//    /dev/fd/1) is written through like the device itself.
//  - P a regular file that is immutable or append-only (chattr +i, +a): refused (InputError), as
//    no rename can replace it.
//  - P a folder: refused (InputError "is a folder").
//  - P's folder missing, not a folder, or not writable: refused (InputError naming the cause).
//  - P a character device or a FIFO (/dev/null, /dev/stdout, a named pipe): written through, i.e.
//    opened and written directly, never renamed over (WriteThrough::kAllow; a FIFO needs a reader
//    at the start). With WriteThrough::kRefuse (the run's result folder, the video) they are
//    refused. Other special files (block devices, sockets) are always refused.
//  - otherwise (P absent or a regular file) the bytes go to a temporary file
//    ".NAME.stratosat-tmp-XXXXXX" beside P (NAME = P's file name, XXXXXX random), created with
//    O_CREAT | O_EXCL so no existing file is ever touched and two writers never share one. Commit()
//    writes what is buffered, fsyncs and renames it over P; destroyed without Commit(), the
//    temporary file is removed.
//  - Every write is checked: a failure (ENOSPC, EFBIG, EIO, EPIPE, ...) throws OutputError with the
//    system's reason at that write. Bytes are buffered kBufferSize at a time, so a failure surfaces
//    within that many bytes (a dozen CSV rows); after it the temporary file is cut back to the
//    bytes of the Write() calls written before, whole, and may still be committed (intact()).
//  - A temporary file is locked (flock) while its writer lives. One whose lock is free was left by a
//    writer that was killed: the next writer of P removes it (RemoveStaleTemps).
#ifndef STRATOSAT_IO_ATOMIC_FILE_H_
#define STRATOSAT_IO_ATOMIC_FILE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/sha256.h"

namespace stratosat {

enum class WriteThrough { kAllow, kRefuse };
enum class TargetKind { kAbsent, kRegular, kDevice };  // kDevice: a character device or a FIFO

// what P is as an output; throws InputError for a link, a folder, a special file other than a
// character device or FIFO (or any special file with kRefuse), a path with no file name, and for
// P's folder missing or not a folder
TargetKind CheckOutputTarget(const std::string& path, WriteThrough wt = WriteThrough::kAllow);

// throws InputError when output names the file input is (the same file through any name, link or
// hard link): an output never replaces an input of the command. role names the input ("the
// scenario file"). Nothing is checked when either does not exist.
void CheckNotAnInput(const std::string& output, const std::string& input, const std::string& role);

// "." + the file name of target (at most 200 bytes of it) + ".stratosat-tmp-"; a temporary file
// of target is this prefix + 6 random letters or digits, in target's folder
std::string TempPrefix(const std::string& target);

// removes the temporary files of target (the pattern above only, regular files only) whose writer
// is gone (their lock is free); returns their paths
std::vector<std::string> RemoveStaleTemps(const std::string& target);

// a temporary file of target created exclusively and locked, first removing stale ones; removed
// on destruction unless renamed
class TempFile {
 public:
  // throws InputError when target's folder is missing, not a folder or not writable, OutputError
  // for other failures (no space for a new file, too many open files)
  explicit TempFile(const std::string& target);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  const std::vector<std::string>& stale_removed() const { return stale_removed_; }
  // renames the file to target (in the same folder) and closes it; throws InputError when target
  // has become a link, folder or special file, OutputError when the rename fails
  void RenameTo(const std::string& target);
  // removes the file now (the destructor does too)
  void Remove();

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::string> stale_removed_;
};

class AtomicFile {
 public:
  // bytes kept in memory before a write
  static constexpr size_t kBufferSize = 4096;

  // throws InputError (the rules above) or OutputError; nothing is created then
  explicit AtomicFile(const std::string& path, WriteThrough wt = WriteThrough::kAllow);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // sets aside `bytes` of disk space for this file now (fallocate), so that later writes of up to
  // that many bytes succeed on a disk that has filled meanwhile; best effort (false when the file
  // system cannot, or is full already); the file is cut to its bytes at Finish()
  bool Reserve(uint64_t bytes);
  // appends text; throws OutputError when a write fails (and on every call after)
  void Write(std::string_view text);
  // writes what is buffered and fsyncs; throws OutputError on failure
  void Finish();
  // Finish(), then renames the temporary file over the path (nothing to rename when written
  // through). After a write error, commits the bytes written before it when intact(), else throws.
  void Commit();
  // the same, to another name in the same folder (never written through)
  void CommitAs(const std::string& path);

  const std::string& path() const { return path_; }
  bool write_through() const { return tmp_ == nullptr; }
  bool failed() const { return !error_.empty(); }
  // after a write error: the file holds exactly the bytes of the Write() calls written before it
  bool intact() const { return intact_; }
  // bytes in the file (all Write()s after Finish()) and their SHA-256
  uint64_t bytes() const { return bytes_; }
  // the Write() calls whose bytes are all in the file (one per CSV line, for the row count)
  uint64_t writes() const { return writes_; }
  std::string sha256() const { return sha_.HexDigest(); }
  const std::vector<std::string>& stale_removed() const;

 private:
  void Flush();
  void CommitTo(const std::string& target);
  [[noreturn]] void Fail(int err, const std::string& what);

  std::string path_;
  std::unique_ptr<TempFile> tmp_;  // null when written through
  int fd_ = -1;
  std::string buf_;
  Sha256 sha_;
  uint64_t bytes_ = 0, writes_ = 0, pending_writes_ = 0;
  std::string error_;
  bool intact_ = true, finished_ = false, committed_ = false, reserved_ = false;
};

// creates the folder (and parents) if needed and returns the folders it created, outermost first;
// throws InputError naming the cause when impossible (a file in the way, a folder that is not
// writable or takes no folder), OutputError for the system's failures (no space, no inodes, I/O)
std::vector<std::string> EnsureDirectory(const std::string& dir);

// removes the folders (EnsureDirectory's list) that are empty, innermost first: a command that
// created its output folder and then wrote nothing leaves no empty folder behind
void RemoveEmptyFolders(const std::vector<std::string>& folders);

// throws the error of creating a file for target in dir that failed with errno e: InputError for
// the user's causes (missing folder, not a folder, not writable, name too long, a link in the
// way), OutputError for the system's (no space, no inodes, I/O error)
[[noreturn]] void ThrowCreateError(const std::string& target, const std::string& dir, int e);

// the folder of path ("." when it has none)
std::string ParentFolder(const std::string& path);

}  // namespace stratosat

#endif  // STRATOSAT_IO_ATOMIC_FILE_H_
