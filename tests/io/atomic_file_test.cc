// The output rules of src/io/atomic_file.h, one class of target at a time: new and regular files
// (temporary file, commit, nothing left behind), unique exclusive temporary names, stale ones of
// killed writers, links, folders, missing or unwritable folders, character devices and FIFOs
// (written through), write errors (/dev/full, the file-size limit) at the write that fails.
#include "io/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "io/output_error.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// the message of the InputError that f throws ("" and a failure when it throws none)
template <typename F>
std::string InputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void ExpectHas(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "expected \"" << part << "\" in: " << text;
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = TempDir("atomic"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, NewFileAppearsOnlyWhenCommitted) {
  {
    AtomicFile f(P("out.json"));
    EXPECT_FALSE(f.write_through());
    f.Write("{\"a\": 1}\n");
    // only the temporary file exists, named by the pattern
    const std::set<std::string> during = Entries(dir_);
    ASSERT_EQ(during.size(), 1u);
    const std::string tmp = *during.begin();
    EXPECT_EQ(tmp.rfind(TempPrefix(P("out.json")), 0), 0u) << tmp;
    EXPECT_EQ(tmp.size(), TempPrefix(P("out.json")).size() + 6);
    f.Commit();
    EXPECT_EQ(f.bytes(), 9u);
    EXPECT_EQ(f.sha256(), Sha256Hex("{\"a\": 1}\n"));
  }
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"out.json"});
  EXPECT_EQ(ReadText(P("out.json")), "{\"a\": 1}\n");
}

TEST_F(AtomicFileTest, NotCommittedLeavesNothingAndKeepsTheOldFile) {
  Write(dir_ / "keep.txt", "old\n");
  {
    AtomicFile f(P("keep.txt"));
    f.Write(std::string(3 * AtomicFile::kBufferSize, 'x'));  // some of it written to disk
  }
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"keep.txt"});
  EXPECT_EQ(ReadText(P("keep.txt")), "old\n");
}

TEST_F(AtomicFileTest, ReplacesARegularFileWhole) {
  Write(dir_ / "r.txt", "old contents that are longer than the new ones\n");
  AtomicFile f(P("r.txt"));
  f.Write("new\n");
  f.Commit();
  EXPECT_EQ(ReadText(P("r.txt")), "new\n");
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"r.txt"});
}

TEST_F(AtomicFileTest, TwoWritersNeverShareATemporaryFile) {
  AtomicFile a(P("same.txt")), b(P("same.txt"));
  std::string text_a, text_b;
  for (int i = 0; i < 2000; ++i) {
    text_a += "a" + std::to_string(i) + "\n";
    text_b += "b" + std::to_string(i) + "\n";
  }
  // interleaved writes: with one shared temporary file the result would mix them
  for (size_t i = 0; i < text_a.size(); i += 100) {
    a.Write(text_a.substr(i, 100));
    b.Write(text_b.substr(i, 100));
  }
  EXPECT_EQ(Entries(dir_).size(), 2u);  // two temporary files
  a.Commit();
  EXPECT_EQ(ReadText(P("same.txt")), text_a);
  b.Commit();
  EXPECT_EQ(ReadText(P("same.txt")), text_b);
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"same.txt"});
}

TEST_F(AtomicFileTest, UsersFilesNamedLikeTemporaryFilesAreNeverTouched) {
  // the old fixed names, near misses of the pattern, another target's, and non-regular entries
  const std::string prefix = TempPrefix(P("t.csv"));
  const std::vector<std::string> users = {".t.csv.tmp." + std::to_string(getpid()),
                                          ".t.csv.tmp",
                                          prefix,
                                          prefix + "abc",
                                          prefix + "abcdefg",
                                          prefix + "abc-ef",
                                          prefix.substr(1) + "abcdef",
                                          TempPrefix(P("u.csv")) + "abcdef"};
  for (const std::string& u : users) Write(dir_ / u, "mine: " + u);
  fs::create_directory(dir_ / (prefix + "Folder"));
  fs::create_symlink(dir_ / users[0], dir_ / (prefix + "Linked"));
  {
    AtomicFile f(P("t.csv"));
    EXPECT_TRUE(f.stale_removed().empty());
    f.Write("data\n");
    f.Commit();
  }
  for (const std::string& u : users) EXPECT_EQ(ReadText(P(u)), "mine: " + u) << u;
  EXPECT_TRUE(fs::is_directory(dir_ / (prefix + "Folder")));
  EXPECT_TRUE(fs::is_symlink(dir_ / (prefix + "Linked")));
  EXPECT_EQ(Entries(dir_).size(), users.size() + 3);
}

TEST_F(AtomicFileTest, StaleTemporaryFileOfAKilledWriterIsRemovedByTheNext) {
  // a child process begins writing and is killed (SIGKILL: no destructor runs)
  const pid_t pid = fork();
  if (pid == 0) {
    AtomicFile f(P("k.csv"));
    f.Write(std::string(2 * AtomicFile::kBufferSize, 'k'));
    kill(getpid(), SIGKILL);
    _exit(1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::set<std::string> left = Entries(dir_);
  ASSERT_EQ(left.size(), 1u) << "the killed writer left its temporary file";
  AtomicFile next(P("k.csv"));
  ASSERT_EQ(next.stale_removed().size(), 1u);
  EXPECT_EQ(fs::path(next.stale_removed()[0]).filename().string(), *left.begin());
  EXPECT_FALSE(fs::exists(dir_ / *left.begin()));
}

TEST_F(AtomicFileTest, LiveWritersTemporaryFileIsKept) {
  // its writer holds the lock: a second writer of the same target leaves it alone
  AtomicFile first(P("live.csv"));
  first.Write("first\n");
  AtomicFile second(P("live.csv"));
  EXPECT_TRUE(second.stale_removed().empty());
  EXPECT_EQ(RemoveStaleTemps(P("live.csv")).size(), 0u);
  first.Commit();
  EXPECT_EQ(ReadText(P("live.csv")), "first\n");
}

TEST_F(AtomicFileTest, SymbolicLinkIsRefusedAndLeftAlone) {
  Write(dir_ / "real.xml", "real\n");
  fs::create_symlink(dir_ / "real.xml", dir_ / "link.xml");
  fs::create_symlink(dir_ / "nowhere.xml", dir_ / "dangling.xml");
  for (const char* name : {"link.xml", "dangling.xml"}) {
    const std::string msg = InputErrorOf([&] { AtomicFile f(P(name)); });
    ExpectHas(msg, P(name));
    ExpectHas(msg, "is a symbolic link");
    // not even written through: the link's target is not an output either
    EXPECT_THROW(AtomicFile(P(name), WriteThrough::kAllow), InputError);
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.xml"));
  EXPECT_EQ(ReadText(P("real.xml")), "real\n");
  EXPECT_FALSE(fs::exists(dir_ / "nowhere.xml"));
  EXPECT_EQ(Entries(dir_), (std::set<std::string>{"real.xml", "link.xml", "dangling.xml"}));
}

TEST_F(AtomicFileTest, LinkPutInPlaceBeforeTheCommitIsNotReplaced) {
  AtomicFile f(P("late.xml"));
  f.Write("data\n");
  Write(dir_ / "elsewhere", "elsewhere\n");
  fs::create_symlink(dir_ / "elsewhere", dir_ / "late.xml");
  ExpectHas(InputErrorOf([&] { f.Commit(); }), "is a symbolic link");
  EXPECT_TRUE(fs::is_symlink(dir_ / "late.xml"));
  EXPECT_EQ(ReadText(P("elsewhere")), "elsewhere\n");
}

TEST_F(AtomicFileTest, FolderIsRefused) {
  fs::create_directory(dir_ / "sub");
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("sub")); }), "is a folder");
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("sub") + "/"); }), "names a folder");
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("sub") + "/.."); }), "names a folder");
  EXPECT_TRUE(fs::is_empty(dir_ / "sub"));
}

TEST_F(AtomicFileTest, MissingFolderOrAFileAsFolderIsRefused) {
  std::string msg = InputErrorOf([&] { AtomicFile f(P("no/such/x.json")); });
  ExpectHas(msg, P("no/such/x.json"));
  ExpectHas(msg, "the folder " + P("no/such") + " does not exist");
  Write(dir_ / "file", "a file\n");
  msg = InputErrorOf([&] { AtomicFile f(P("file/x.json")); });
  ExpectHas(msg, P("file") + " is not a folder");
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"file"});
}

TEST_F(AtomicFileTest, UnwritableFolderIsRefused) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes into any folder whatever its mode";
  fs::create_directory(dir_ / "ro");
  chmod((dir_ / "ro").c_str(), 0555);
  const std::string msg = InputErrorOf([&] { AtomicFile f(P("ro/x.json")); });
  chmod((dir_ / "ro").c_str(), 0755);
  ExpectHas(msg, "is not writable");
  EXPECT_TRUE(fs::is_empty(dir_ / "ro"));
}

TEST_F(AtomicFileTest, FolderWhereNoFileCanBeCreatedIsRefused) {
  // for root too: sysfs lets nobody create a file
  if (!fs::is_directory("/sys/kernel")) GTEST_SKIP() << "no /sys/kernel";
  const std::string msg = InputErrorOf([&] { AtomicFile f("/sys/kernel/stratosat_test.json"); });
  ExpectHas(msg, "/sys/kernel/stratosat_test.json");
  ExpectHas(msg, "the folder /sys/kernel is not writable");
}

TEST_F(AtomicFileTest, CharacterDeviceIsWrittenThroughNeverReplaced) {
  struct stat before, after;
  ASSERT_EQ(stat("/dev/null", &before), 0);
  {
    AtomicFile f("/dev/null");
    EXPECT_TRUE(f.write_through());
    f.Write(std::string(3 * AtomicFile::kBufferSize, 'n'));
    f.Commit();
    EXPECT_EQ(f.bytes(), 3 * AtomicFile::kBufferSize);
  }
  ASSERT_EQ(stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(before.st_rdev, after.st_rdev);
  // refused where only regular files are accepted (a run's results, the video)
  ExpectHas(InputErrorOf([&] { AtomicFile f("/dev/null", WriteThrough::kRefuse); }),
            "/dev/null: is a character device, not a regular file");
}

TEST_F(AtomicFileTest, FifoIsWrittenThroughToItsReader) {
  ASSERT_EQ(mkfifo(P("pipe").c_str(), 0644), 0);
  // no reader: refused at once instead of waiting for one forever
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("pipe")); }), "is a FIFO that no program reads");
  const int reader = open(P("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  {
    AtomicFile f(P("pipe"));
    EXPECT_TRUE(f.write_through());
    f.Write("through the pipe\n");  // below the pipe's capacity (64 KiB): no reader loop needed
    f.Commit();
  }
  char buf[64] = {};
  const ssize_t n = read(reader, buf, sizeof buf - 1);
  close(reader);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<size_t>(n) : 0), "through the pipe\n");
  struct stat st;
  ASSERT_EQ(lstat(P("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"pipe"});
}

TEST_F(AtomicFileTest, FullDeviceFailsAtTheWrite) {
  // /dev/full: every write fails with ENOSPC, as on a full disk
  AtomicFile f("/dev/full");
  try {
    for (int i = 0; i < 10; ++i) f.Write(std::string(AtomicFile::kBufferSize / 2, 'f'));
    ADD_FAILURE() << "no OutputError within 5 buffers";
  } catch (const OutputError& e) {
    ExpectHas(e.what(), "/dev/full: could not be written: No space left on device");
  }
  EXPECT_TRUE(f.failed());
  EXPECT_FALSE(f.intact());  // a device cannot be cut back
  EXPECT_THROW(f.Write("more"), OutputError);
  EXPECT_THROW(f.Commit(), OutputError);
}

TEST_F(AtomicFileTest, SmallOutputToAFullDeviceFailsAtTheCommit) {
  AtomicFile f("/dev/full");
  f.Write("{}\n");  // buffered
  EXPECT_THROW(f.Commit(), OutputError);
}

// what a child process under a file-size limit of `limit` bytes saw writing `row`s
struct LimitedWrite {
  int rows_before_error = -1;  // the Write() that failed (-1: none)
  bool intact = false, committed = false;
  std::string message;
};

LimitedWrite WriteUnderFileSizeLimit(const std::string& path, rlim_t limit,
                                     const std::string& row) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    // ignored SIGXFSZ: the write beyond the limit fails with EFBIG instead of killing the process
    signal(SIGXFSZ, SIG_IGN);
    const rlimit lim = {limit, limit};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::string report;
    try {
      AtomicFile f(path);
      int i = 0;
      try {
        for (; i < 100000; ++i) f.Write(row);
        report = "-1\n0\n0\nno error\n";
      } catch (const OutputError& e) {
        const bool intact = f.intact();
        f.Commit();  // the whole rows before the error
        report = std::to_string(i) + "\n" + (intact ? "1" : "0") + "\n1\n" + e.what() + "\n";
      }
    } catch (const std::exception& e) {
      report = "-1\n0\n0\n" + std::string(e.what()) + "\n";
    }
    if (write(fds[1], report.data(), report.size()) < 0) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  LimitedWrite r;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) r.rows_before_error = std::stoi(line);
  if (std::getline(in, line)) r.intact = line == "1";
  if (std::getline(in, line)) r.committed = line == "1";
  std::getline(in, r.message);
  return r;
}

TEST_F(AtomicFileTest, FileSizeLimitIsNoticedWithinABufferAndWholeRowsAreKept) {
  // rows of 100 bytes under a limit of 10000 bytes + 50: the write of the buffer that crosses the
  // limit fails (EFBIG), at most kBufferSize / 100 + 1 rows after the last one that fits
  const std::string row = std::string(99, 'r') + "\n";
  const rlim_t limit = 10050;
  const LimitedWrite r = WriteUnderFileSizeLimit(P("big.csv"), limit, row);
  ExpectHas(r.message, P("big.csv") + ": could not be written: File too large");
  ASSERT_GE(r.rows_before_error, 0);
  EXPECT_LE(r.rows_before_error, static_cast<int>(limit / 100 + AtomicFile::kBufferSize / 100 + 1));
  EXPECT_TRUE(r.intact);
  EXPECT_TRUE(r.committed);
  // the committed file: whole rows only, within the limit, no temporary file left
  const std::string kept = ReadText(P("big.csv"));
  EXPECT_LE(kept.size(), limit);
  EXPECT_GT(kept.size(), limit - AtomicFile::kBufferSize - row.size());
  EXPECT_EQ(kept.size() % row.size(), 0u);
  EXPECT_EQ(kept, [&] {
    std::string s;
    for (size_t i = 0; i < kept.size() / row.size(); ++i) s += row;
    return s;
  }());
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"big.csv"});
}

TEST_F(AtomicFileTest, CommitAsAnotherNameInTheSameFolder) {
  Write(dir_ / "a.csv", "complete\n");
  AtomicFile f(P("a.csv"));
  f.Write("partial\n");
  f.CommitAs(P("a.partial.csv"));
  EXPECT_EQ(ReadText(P("a.csv")), "complete\n");
  EXPECT_EQ(ReadText(P("a.partial.csv")), "partial\n");
  EXPECT_EQ(Entries(dir_), (std::set<std::string>{"a.csv", "a.partial.csv"}));
}

TEST_F(AtomicFileTest, BytesAndChecksumAreThoseOfTheFile) {
  AtomicFile f(P("sum.csv"));
  std::string all;
  for (int i = 0; i < 1000; ++i) {
    const std::string line = std::to_string(i * 0.1) + "," + std::to_string(i) + "\n";
    f.Write(line);
    all += line;
  }
  f.Commit();
  EXPECT_EQ(f.writes(), 1000u);
  EXPECT_EQ(f.bytes(), all.size());
  EXPECT_EQ(f.sha256(), Sha256Hex(ReadText(P("sum.csv"))));
}

TEST_F(AtomicFileTest, EnsureDirectoryNamesTheCause) {
  EnsureDirectory(P("a/b/c"));
  EXPECT_TRUE(fs::is_directory(dir_ / "a/b/c"));
  EnsureDirectory(P("a/b/c"));  // exists: fine
  Write(dir_ / "f", "x");
  ExpectHas(InputErrorOf([&] { EnsureDirectory(P("f")); }), "a file of that name exists");
  ExpectHas(InputErrorOf([&] { EnsureDirectory(P("f/sub")); }), "cannot create output folder");
  fs::create_symlink(dir_ / "nothing", dir_ / "dangling");
  ExpectHas(InputErrorOf([&] { EnsureDirectory(P("dangling")); }), "symbolic link to nothing");
  // a link to a folder is a folder
  fs::create_directory_symlink(dir_ / "a", dir_ / "to_a");
  EnsureDirectory(P("to_a"));
}

TEST_F(AtomicFileTest, LinkToADeviceIsWrittenThroughAndStaysALink) {
  // /dev/stdout, /dev/fd/N and /proc/self/fd/N are such links; a user's link to /dev/null too
  struct stat before, after;
  ASSERT_EQ(stat("/dev/null", &before), 0);
  fs::create_symlink("/dev/null", dir_ / "null");
  {
    AtomicFile f(P("null"));
    EXPECT_TRUE(f.write_through());
    f.Write("through the link\n");
    f.Commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
  EXPECT_EQ(fs::read_symlink(dir_ / "null"), "/dev/null");
  ASSERT_EQ(stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(before.st_rdev, after.st_rdev);
  EXPECT_EQ(Entries(dir_), std::set<std::string>{"null"});
  // where only regular files are accepted, the link is refused like any other
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("null"), WriteThrough::kRefuse); }),
            "is a symbolic link");
  // a link to a folder or a loop of links: refused, named as such
  fs::create_directory(dir_ / "sub");
  fs::create_symlink(dir_ / "sub", dir_ / "to_sub");
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("to_sub")); }), "is a symbolic link to a folder");
  fs::create_symlink(dir_ / "loop_b", dir_ / "loop_a");
  fs::create_symlink(dir_ / "loop_a", dir_ / "loop_b");
  ExpectHas(InputErrorOf([&] { AtomicFile f(P("loop_a")); }), "in a loop of links");
}

TEST_F(AtomicFileTest, ImmutableOrAppendOnlyTargetIsRefusedBeforeAnyWrite) {
  // chattr +i / +a: no rename can replace the file, so the output is refused at the start (a run
  // would otherwise fail only at its commit, after all its work)
  for (const int flag : {FS_IMMUTABLE_FL, FS_APPEND_FL}) {
    Write(dir_ / "fixed.json", "fixed\n");
    const int fd = open(P("fixed.json").c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    int flags = 0;
    if (ioctl(fd, FS_IOC_GETFLAGS, &flags) != 0 ||
        (flags |= flag, ioctl(fd, FS_IOC_SETFLAGS, &flags)) != 0) {
      close(fd);
      GTEST_SKIP() << "the file system or the user cannot set chattr flags";
    }
    const std::string msg = InputErrorOf([&] { AtomicFile f(P("fixed.json")); });
    ExpectHas(msg, P("fixed.json") + ": is immutable or append-only");
    flags &= ~flag;
    ioctl(fd, FS_IOC_SETFLAGS, &flags);
    close(fd);
    EXPECT_EQ(ReadText(P("fixed.json")), "fixed\n");
    EXPECT_EQ(Entries(dir_), std::set<std::string>{"fixed.json"});
  }
}

TEST_F(AtomicFileTest, OutputThatIsAnInputIsRefused) {
  Write(dir_ / "params.toml", "input\n");
  fs::create_hard_link(dir_ / "params.toml", dir_ / "hard.toml");
  fs::create_symlink(dir_ / "params.toml", dir_ / "soft.toml");
  // the same name, another spelling of it, a hard link; the input named through a link
  for (const std::string& out : {P("params.toml"), P("./params.toml"), P("hard.toml")}) {
    ExpectHas(InputErrorOf([&] { CheckNotAnInput(out, P("params.toml"), "the parameter file"); }),
              out + ": is the parameter file (" + P("params.toml") + ")");
  }
  ExpectHas(InputErrorOf([&] { CheckNotAnInput(P("params.toml"), P("soft.toml"), "the input"); }),
            "is the input");
  // another file, a new name, no input: fine
  Write(dir_ / "other.xml", "other\n");
  CheckNotAnInput(P("other.xml"), P("params.toml"), "the parameter file");
  CheckNotAnInput(P("new.xml"), P("params.toml"), "the parameter file");
  CheckNotAnInput(P("other.xml"), "", "the parameter file");
  EXPECT_EQ(ReadText(P("params.toml")), "input\n");
}

TEST_F(AtomicFileTest, EnsureDirectoryReportsWhatItCreatedAndRemovesItWhenEmpty) {
  EXPECT_EQ(EnsureDirectory(P("a/b/c")), (std::vector<std::string>{P("a"), P("a/b"), P("a/b/c")}));
  EXPECT_TRUE(EnsureDirectory(P("a/b/c")).empty());  // all there already
  Write(dir_ / "a" / "kept", "x");
  RemoveEmptyFolders({P("a"), P("a/b"), P("a/b/c")});
  EXPECT_EQ(Entries(dir_ / "a"), std::set<std::string>{"kept"});  // a holds a file: it stays
  EXPECT_EQ(EnsureDirectory(P("n/m")), (std::vector<std::string>{P("n"), P("n/m")}));
  RemoveEmptyFolders({P("n"), P("n/m")});
  EXPECT_FALSE(fs::exists(dir_ / "n"));
  // a file system that takes no new folder (procfs): the user's error, named ("no folder can be
  // created in /proc/self" for root, "/proc/self is not writable" for others)
  const std::string proc = InputErrorOf([] { EnsureDirectory("/proc/self/stratosat_test"); });
  ExpectHas(proc, "/proc/self");
  ExpectHas(proc, "(accepted: a folder you can write to)");
}

// /dev/tty in a process without a controlling terminal: a device that is not there, not "a FIFO
// that no program reads" (the message named the wrong cause)
TEST_F(AtomicFileTest, DeviceWithNothingBehindItIsNamedAsSuch) {
  const std::string out = P("message");
  const pid_t pid = fork();
  if (pid == 0) {
    setsid();  // no controlling terminal from here on
    std::string msg;
    try {
      AtomicFile f("/dev/tty");
      msg = "opened";
    } catch (const InputError& e) {
      msg = e.what();
    } catch (const std::exception& e) {
      msg = std::string("other: ") + e.what();
    }
    std::ofstream(out) << msg;
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const std::string msg = ReadText(out);
  ExpectHas(msg, "/dev/tty: is a device that cannot be opened");
  EXPECT_EQ(msg.find("FIFO"), std::string::npos) << msg;
}

}  // namespace
}  // namespace stratosat
