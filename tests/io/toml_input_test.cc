// Reading TOML input (src/io/toml_input.cc): hostile texts are InputErrors with their line, never
// a crash; the file checks give the system's reason; type names in messages are the value's.
#include "io/toml_input.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <random>
#include <string>

#include "io/input_error.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) out += s;
  return out;
}

// the message of parsing text, or "" when it parses
std::string ParseMessage(const std::string& text) {
  try {
    TomlInput in(text, "t.toml");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(TomlInputTest, DeepKeysAreRefusedWithTheirLine) {
  // 100000 components: toml++ nests one table per component and overflowed the stack (SIGSEGV)
  const int n = 100000;
  const std::string lead = "[a]\nx = 1 # a comment. with. dots.\ns = \"q.q.q\"\n";  // lines 1-3
  const std::string texts[] = {
      lead + "[" + Repeat("b.", n) + "c]\n",            // a table header
      lead + "k" + Repeat(".b", n) + " = 1\n",          // a dotted key
      lead + "t = { " + Repeat("b.", n) + "c = 1 }\n",  // a key inside an inline table
      lead + "[[" + Repeat("\"b\" . ", n) + "'c']]\n",  // quoted parts, spaces, [[array]]
  };
  for (const std::string& text : texts) {
    const std::string msg = ParseMessage(text);
    EXPECT_EQ(msg.rfind("t.toml: line 4: a key of ", 0), 0u) << msg.substr(0, 200);
    EXPECT_NE(msg.find("dotted components (accepted: keys of at most 16 components"),
              std::string::npos)
        << msg.substr(0, 200);
  }
}

TEST(TomlInputTest, DotsOutsideKeysDoNotCount) {
  // strings, comments, numbers and times hold dots of their own; 16 components are accepted
  const std::string text = "# " + Repeat("a.", 100) + "\n" + "[s]\n" + "a = \"" +
                           Repeat("x.", 100) + "\"\n" + "b = '" + Repeat("y.", 100) + "'\n" +
                           "c = \"\"\"\n" + Repeat("m.\"q\".", 50) + "\n\"\"\"\n" + "d = '''" +
                           Repeat("n.", 50) + "'''\n" + "e = [" + Repeat("1.5, ", 200) + "2.5]\n" +
                           "f = 07:32:00.999\n" + "g = { h = 1.5, i = 2.5 }\n" + "j = \"esc \\\" " +
                           Repeat(".", 50) + "\"\n" + Repeat("k.", 15) + "z = 1\n";
  EXPECT_EQ(ParseMessage(text), "");
  EXPECT_NE(ParseMessage("[s]\n" + Repeat("k.", 16) + "z = 1\n"), "");
}

TEST(TomlInputTest, MessagesNameTheValuesType) {
  const TomlInput in("[s]\ni = 3\nf = 2.5\nd = 1979-05-27\nb = true\n", "t.toml");
  for (const auto& [key, type] : {std::pair<const char*, const char*>{"i", "is an integer"},
                                  {"f", "is a number"},
                                  {"d", "is a date"},
                                  {"b", "is a boolean"}}) {
    try {
      in.String("s", key);
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(type) + ", expected a string"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(TomlInputTest, FilesThatCannotBeReadSayWhy) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("stratosat_toml_input_" + std::to_string(rd()));
  fs::create_directories(dir / "folder");
  fs::create_symlink(dir / "a", dir / "b");
  fs::create_symlink(dir / "b", dir / "a");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0644), 0);
  EXPECT_EQ(ReadableFileProblem(""), "an empty file name");
  EXPECT_EQ(ReadableFileProblem(std::string("x\0y", 3)), "the file name contains a NUL character");
  EXPECT_EQ(ReadableFileProblem((dir / "folder").string()), "is a folder, not a file");
  EXPECT_EQ(ReadableFileProblem((dir / "fifo").string()), "is not a regular file");
  EXPECT_EQ(ReadableFileProblem((dir / "missing").string()),
            "cannot open file: No such file or directory");
  EXPECT_EQ(ReadableFileProblem((dir / "a").string()),
            "cannot open file: Too many levels of symbolic links");
  EXPECT_EQ(ReadableFileProblem(std::string(STRATOSAT_MODELS_DIR) + "/params.toml"), "");
  try {
    TomlInput::FromFile((dir / "fifo").string());  // must not block on the FIFO
    ADD_FAILURE() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "fifo").string() +
                                         ": is not a regular file (accepted: a readable TOML "
                                         "text file)");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
