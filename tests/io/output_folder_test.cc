// A run's output folder (src/io/output_folder.h): created when missing, locked against a second
// run (in this process or another, naming it), released however its owner ends, refused when it
// cannot be a folder.
#include "io/output_folder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "io/input_error.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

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

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = TempDir("output_folder"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFolderTest, CreatesTheFolderAndRemovesItsLockAtTheEnd) {
  const fs::path out = dir_ / "a" / "b";
  {
    OutputFolder f(out.string());
    EXPECT_TRUE(fs::is_directory(out));
    EXPECT_TRUE(fs::exists(out / OutputFolder::kLockName));
    EXPECT_EQ(ReadText((out / OutputFolder::kLockName).string()), std::to_string(getpid()) + "\n");
    EXPECT_EQ(f.Path("x.csv"), (out / "x.csv").string());
    std::ofstream(f.Path("x.csv")) << "x\n";
  }
  EXPECT_EQ(Entries(out), std::set<std::string>{"x.csv"});  // the lock is gone
}

TEST_F(OutputFolderTest, SecondHolderInThisProcessIsRefused) {
  OutputFolder first(dir_.string());
  const std::string msg = InputErrorOf([&] { OutputFolder second(dir_.string()); });
  EXPECT_NE(msg.find(dir_.string() + ": another stratosat run (process " +
                     std::to_string(getpid()) + ") is writing into this folder"),
            std::string::npos)
      << msg;
}

TEST_F(OutputFolderTest, HolderInAnotherProcessIsNamedThenReleasedWhenItEnds) {
  int ready[2], go[2];
  ASSERT_EQ(pipe(ready), 0);
  ASSERT_EQ(pipe(go), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    OutputFolder f(dir_.string());
    char c = 1;
    if (write(ready[1], &c, 1) != 1 || read(go[0], &c, 1) != 1) _exit(2);
    _exit(0);  // no destructor: the lock ends with the process
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  const std::string msg = InputErrorOf([&] { OutputFolder second(dir_.string()); });
  EXPECT_NE(msg.find("(process " + std::to_string(pid) + ")"), std::string::npos) << msg;
  ASSERT_EQ(write(go[1], &c, 1), 1);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // the child's lock file is still there; it is taken over, then removed
  EXPECT_TRUE(fs::exists(dir_ / OutputFolder::kLockName));
  { OutputFolder after(dir_.string()); }
  EXPECT_FALSE(fs::exists(dir_ / OutputFolder::kLockName));
  for (int fd : {ready[0], ready[1], go[0], go[1]}) close(fd);
}

TEST_F(OutputFolderTest, KilledHolderReleasesTheLock) {
  const pid_t pid = fork();
  if (pid == 0) {
    OutputFolder f(dir_.string());
    kill(getpid(), SIGKILL);
    _exit(1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  OutputFolder after(dir_.string());  // does not throw
}

TEST_F(OutputFolderTest, WhatCannotBeAFolderIsRefused) {
  std::ofstream(dir_ / "file") << "x";
  EXPECT_NE(InputErrorOf([&] {
              OutputFolder f((dir_ / "file").string());
            }).find("cannot create output folder"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              OutputFolder f((dir_ / "file" / "sub").string());
            }).find("cannot create output folder"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              OutputFolder f("/proc/stratosat_test/out");
            }).find("/proc/stratosat_test"),
            std::string::npos);
  // the lock file as a link: never followed
  fs::create_directory(dir_ / "d");
  fs::create_symlink(dir_ / "file", dir_ / "d" / OutputFolder::kLockName);
  EXPECT_NE(InputErrorOf([&] { OutputFolder f((dir_ / "d").string()); }).find("symbolic link"),
            std::string::npos);
  EXPECT_EQ(ReadText((dir_ / "file").string()), "x");
}

TEST_F(OutputFolderTest, UnwritableFolderIsRefused) {
  // for root too: sysfs lets nobody create a file
  if (!fs::is_directory("/sys/kernel")) GTEST_SKIP() << "no /sys/kernel";
  const std::string msg = InputErrorOf([] { OutputFolder f("/sys/kernel"); });
  EXPECT_NE(msg.find("/sys/kernel: the output folder is not writable"), std::string::npos) << msg;
}

// a file at the lock's name that cannot be a stratosat lock (a user's data, a hard link to another
// file, a FIFO, a device node): refused and left exactly as it was, never truncated or removed
TEST_F(OutputFolderTest, ForeignFileAtTheLockNameIsLeftAlone) {
  const fs::path out = dir_ / "out", lock = out / OutputFolder::kLockName;
  fs::create_directory(out);
  std::ofstream(lock) << "my notes\n";
  EXPECT_NE(InputErrorOf([&] { OutputFolder f(out.string()); }).find("holds data other than"),
            std::string::npos);
  EXPECT_EQ(ReadText(lock.string()), "my notes\n");
  fs::remove(lock);

  std::ofstream(dir_ / "precious") << "precious\n";
  fs::create_hard_link(dir_ / "precious", lock);
  EXPECT_NE(InputErrorOf([&] { OutputFolder f(out.string()); }).find("other names"),
            std::string::npos);
  EXPECT_EQ(ReadText((dir_ / "precious").string()), "precious\n");
  EXPECT_TRUE(fs::exists(lock));
  fs::remove(lock);

  ASSERT_EQ(mkfifo(lock.c_str(), 0644), 0);
  EXPECT_NE(InputErrorOf([&] { OutputFolder f(out.string()); }).find("is not a regular file"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(lock));
  fs::remove(lock);

  if (mknod(lock.c_str(), S_IFCHR | 0644, makedev(1, 3)) == 0) {  // as root: a /dev/null node
    EXPECT_NE(InputErrorOf([&] { OutputFolder f(out.string()); }).find("is not a regular file"),
              std::string::npos);
    EXPECT_TRUE(fs::is_character_file(lock));
    fs::remove(lock);
  }
}

// what a killed run leaves (its process id, or nothing when it died before writing it) is taken
// over, and removed at the end
TEST_F(OutputFolderTest, LockFileOfAKilledRunIsTakenOver) {
  for (const char* left : {"123456\n", ""}) {
    std::ofstream(dir_ / OutputFolder::kLockName) << left;
    {
      OutputFolder f(dir_.string());
      EXPECT_EQ(ReadText((dir_ / OutputFolder::kLockName).string()),
                std::to_string(getpid()) + "\n");
    }
    EXPECT_FALSE(fs::exists(dir_ / OutputFolder::kLockName));
  }
}

// a folder the run created and left empty (refused, or nothing written) is removed again; one that
// holds a file, or existed before, stays
TEST_F(OutputFolderTest, FoldersItCreatedAreRemovedWhenLeftEmpty) {
  { OutputFolder f((dir_ / "a" / "b").string()); }
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  {
    OutputFolder f((dir_ / "a" / "b").string());
    std::ofstream(f.Path("result.csv")) << "x\n";
  }
  EXPECT_TRUE(fs::exists(dir_ / "a" / "b" / "result.csv"));
  { OutputFolder f(dir_.string()); }
  EXPECT_TRUE(fs::is_directory(dir_));
}

// procfs and names too long for the lock: the user's errors (exit 2), not write errors
TEST_F(OutputFolderTest, FolderThatTakesNoLockIsTheUsersError) {
  // root: "no file can be created in the folder" (ENOENT); others: "not writable" (EACCES)
  EXPECT_NE(InputErrorOf([] {
              OutputFolder f("/proc/self");
            }).find("(accepted: a folder you can write to)"),
            std::string::npos);
}

}  // namespace
}  // namespace stratosat
