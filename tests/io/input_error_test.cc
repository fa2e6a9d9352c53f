// InputError (src/io/input_error.h): the message "FILE: KEY: problem (accepted: ...)" with its
// empty parts left out, the same text from Format and from the constructor, and the type the CLI
// maps to exit code 2.
#include "io/input_error.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace stratosat {
namespace {

TEST(InputErrorTest, AllFourParts) {
  EXPECT_EQ(InputError::Format("p.toml", "tether.l (line 3)", "out of range: -1", "0 < l <= 1e5 m"),
            "p.toml: tether.l (line 3): out of range: -1 (accepted: 0 < l <= 1e5 m)");
}

TEST(InputErrorTest, EmptyKeyIsLeftOut) {
  EXPECT_EQ(InputError::Format("p.toml", "", "is a folder, not a file", "a TOML text file"),
            "p.toml: is a folder, not a file (accepted: a TOML text file)");
}

TEST(InputErrorTest, EmptyAcceptedIsLeftOut) {
  EXPECT_EQ(InputError::Format("p.toml", "s.k", "missing required key", ""),
            "p.toml: s.k: missing required key");
}

TEST(InputErrorTest, OnlyFileAndProblem) {
  EXPECT_EQ(InputError::Format("p.toml", "", "cannot read file", ""), "p.toml: cannot read file");
}

TEST(InputErrorTest, PartsAreNotInterpreted) {
  // colons, parentheses and percent signs inside a part are copied as they are
  EXPECT_EQ(InputError::Format("C:%s.toml", "a: b", "(x) %d", "1 (or 2)"),
            "C:%s.toml: a: b: (x) %d (accepted: 1 (or 2))");
}

TEST(InputErrorTest, ConstructorBuildsTheFormattedMessage) {
  const InputError e("f", "k", "bad", "good");
  EXPECT_STREQ(e.what(), InputError::Format("f", "k", "bad", "good").c_str());
  // accepted defaults to empty
  EXPECT_STREQ(InputError("f", "k", "bad").what(), "f: k: bad");
  // the one-string form keeps its text verbatim
  EXPECT_STREQ(InputError("command line: --fps: out of range: 0").what(),
               "command line: --fps: out of range: 0");
}

TEST(InputErrorTest, IsARuntimeError) {
  // main.cc catches InputError (exit 2) before std::exception (exit 1): it must be its own type,
  // derived from std::runtime_error, so that both catch clauses see it
  try {
    throw InputError("f", "", "bad");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(dynamic_cast<const InputError*>(&e), nullptr);
    EXPECT_STREQ(e.what(), "f: bad");
  }
}

}  // namespace
}  // namespace stratosat
