// The validated TOML reader (src/io/toml_input.h): every accessor's accepted values, and for every
// refused value a message "FILE: KEY (line N): problem (accepted: ...)" that names the file, the
// key, the line and what would be accepted. FromFile on the files a hostile user can name instead
// of a TOML file: missing, a folder, devices, a FIFO (refused without being opened: reading one
// waits for a writer forever), an empty file, a file with a UTF-8 byte order mark.
#include "io/toml_input.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <thread>

#include "io/input_error.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

// the message of the InputError that f throws, or "" (and a test failure) when it throws none
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// a temporary folder removed with everything in it when the object goes
class TempFolder {
 public:
  TempFolder() : dir_(TempDir("toml_input_test")) {}
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Number: ranges

TEST(TomlInputNumberTest, ClosedRangeAcceptsBothEnds) {
  const TomlInput in("[s]\nlo = 0.0\nhi = 10\nmid = 2.5\n", "f.toml");
  EXPECT_EQ(in.Number("s", "lo", 0.0, false, 10.0, "m"), 0.0);
  EXPECT_EQ(in.Number("s", "hi", 0.0, false, 10.0, "m"), 10.0);
  EXPECT_EQ(in.Number("s", "mid", 0.0, false, 10.0, "m"), 2.5);
}

TEST(TomlInputNumberTest, OpenLowerEndRefusesItsBoundAndAcceptsTheNextDouble) {
  // 5e-324 is the smallest positive double: the first value above an open bound at 0
  const TomlInput in("[s]\nzero = 0.0\nnegzero = -0.0\ntiny = 5e-324\n", "f.toml");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "zero", 0.0, true, 10.0, "m"); }),
            "f.toml: s.zero (line 2): out of range: 0 (accepted: 0 < zero <= 10 m)");
  // -0.0 == 0.0: refused by the open bound as well
  EXPECT_TRUE(
      Contains(ErrorOf([&] { in.Number("s", "negzero", 0.0, true, 10.0, "m"); }), "out of range"));
  EXPECT_EQ(in.Number("s", "tiny", 0.0, true, 10.0, "m"),
            std::numeric_limits<double>::denorm_min());
}

TEST(TomlInputNumberTest, OutsideEitherEndIsRefusedWithTheRange) {
  const TomlInput in("[s]\nbelow = -1e-300\nabove = 10.5\n", "f.toml");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "below", 0.0, false, 10.0, "m"); }),
            "f.toml: s.below (line 2): out of range: -1e-300 (accepted: 0 <= below <= 10 m)");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "above", 0.0, false, 10.0, ""); }),
            "f.toml: s.above (line 3): out of range: 10.5 (accepted: 0 <= above <= 10)");
}

TEST(TomlInputNumberTest, ValueJustOutsideIsPrintedDistinctFromTheBound) {
  // 1.0000000000000002 = nextafter(1, 2): rounded to 10 digits it would read "out of range: 1" next
  // to "<= 1", a message that contradicts itself; the printed value must read back as the value
  const TomlInput in("[s]\nk = 1.0000000000000002\n", "f.toml");
  const std::string msg = ErrorOf([&] { in.Number("s", "k", 0.0, false, 1.0, ""); });
  const std::string tag = "out of range: ";
  ASSERT_TRUE(Contains(msg, tag)) << msg;
  const std::string printed = msg.substr(msg.find(tag) + tag.size());
  EXPECT_EQ(std::strtod(printed.c_str(), nullptr), std::nextafter(1.0, 2.0)) << msg;
}

TEST(TomlInputNumberTest, MissingKeyNamesItAndTheRange) {
  const TomlInput in("[s]\nother = 1\n", "f.toml");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "k", 0.0, true, 1e10, "kg"); }),
            "f.toml: s.k: missing required key (accepted: 0 < k <= 1e+10 kg)");
  // a missing section is a missing key too
  EXPECT_EQ(ErrorOf([&] { in.Number("t", "k", 1.0, false, 2.0, "s"); }),
            "f.toml: t.k: missing required key (accepted: 1 <= k <= 2 s)");
}

// ---------------------------------------------------------------------------------------------
// NumberFrom: what counts as a number

TEST(TomlInputNumberFromTest, IntegersAndFloatsAreNumbers) {
  const TomlInput in(
      "[s]\ni = 7\nneg = -3\nhex = 0x10\nf = 2.5\ne = 1e3\nbig = 9007199254740993\n"
      "under = 1_000\n",
      "f.toml");
  const auto num = [&](const char* k) {
    return in.NumberFrom(*in.Node("s", k), std::string("s.") + k, "any");
  };
  EXPECT_EQ(num("i"), 7.0);
  EXPECT_EQ(num("neg"), -3.0);
  EXPECT_EQ(num("hex"), 16.0);
  EXPECT_EQ(num("f"), 2.5);
  EXPECT_EQ(num("e"), 1000.0);
  // 2^53 + 1 has no double: the nearest one (ties to even), 2^53
  EXPECT_EQ(num("big"), 9007199254740992.0);
  EXPECT_EQ(num("under"), 1000.0);
}

TEST(TomlInputNumberFromTest, NanAndInfinitiesAreRefused) {
  const TomlInput in("[s]\na = nan\nb = -nan\nc = inf\nd = -inf\ne = +inf\n", "f.toml");
  const auto msg = [&](const char* k) {
    return ErrorOf([&] { in.NumberFrom(*in.Node("s", k), std::string("s.") + k, "0 <= x <= 1"); });
  };
  EXPECT_EQ(msg("a"), "f.toml: s.a (line 2): is NaN (accepted: 0 <= x <= 1)");
  EXPECT_EQ(msg("b"), "f.toml: s.b (line 3): is NaN (accepted: 0 <= x <= 1)");
  EXPECT_EQ(msg("c"), "f.toml: s.c (line 4): is infinite (accepted: 0 <= x <= 1)");
  EXPECT_EQ(msg("d"), "f.toml: s.d (line 5): is infinite (accepted: 0 <= x <= 1)");
  EXPECT_EQ(msg("e"), "f.toml: s.e (line 6): is infinite (accepted: 0 <= x <= 1)");
}

TEST(TomlInputNumberFromTest, OtherTypesAreRefusedWithTheirType) {
  // a string holding a number is not converted: "5" is a string
  const TomlInput in(
      "[s]\nstr = \"5\"\nbool = true\narr = [1, 2]\ntab = { a = 1 }\ndate = 2014-06-01\n"
      "time = 12:00:00\ndt = 2014-06-01T12:00:00Z\n",
      "f.toml");
  const auto msg = [&](const char* k) {
    return ErrorOf([&] { in.NumberFrom(*in.Node("s", k), std::string("s.") + k, "a number"); });
  };
  EXPECT_EQ(msg("str"),
            "f.toml: s.str (line 2): is a string, expected a number (accepted: a number)");
  EXPECT_EQ(msg("bool"),
            "f.toml: s.bool (line 3): is a boolean, expected a number (accepted: a number)");
  EXPECT_EQ(msg("arr"),
            "f.toml: s.arr (line 4): is an array, expected a number (accepted: a number)");
  EXPECT_EQ(msg("tab"),
            "f.toml: s.tab (line 5): is a table, expected a number (accepted: a number)");
  EXPECT_EQ(msg("date"),
            "f.toml: s.date (line 6): is a date, expected a number (accepted: a number)");
  EXPECT_EQ(msg("time"),
            "f.toml: s.time (line 7): is a time, expected a number (accepted: a number)");
  EXPECT_EQ(msg("dt"),
            "f.toml: s.dt (line 8): is a date-time, expected a number (accepted: a number)");
}

TEST(TomlInputNumberFromTest, NumberUsesNumberFromsRules) {
  const TomlInput in("[s]\nb = false\nn = nan\n", "f.toml");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "b", 0.0, false, 1.0, ""); }),
            "f.toml: s.b (line 2): is a boolean, expected a number (accepted: 0 <= b <= 1)");
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "n", 0.0, false, 1.0, ""); }),
            "f.toml: s.n (line 3): is NaN (accepted: 0 <= n <= 1)");
}

// ---------------------------------------------------------------------------------------------
// Choice and String

TEST(TomlInputChoiceTest, AcceptsOnlyTheListedValues) {
  const TomlInput in("[s]\nok = \"rk4\"\nbad = \"RK4\"\nnum = 4\nflt = 4.0\n", "f.toml");
  EXPECT_EQ(in.Choice("s", "ok", {"euler", "rk4"}), "rk4");
  // exact match: case matters
  EXPECT_EQ(ErrorOf([&] {
              in.Choice("s", "bad", {"euler", "rk4"});
            }),
            "f.toml: s.bad (line 3): unknown value \"RK4\" (accepted: euler, rk4)");
  // a number is a number, not "not a number"
  EXPECT_EQ(ErrorOf([&] {
              in.Choice("s", "num", {"euler", "rk4"});
            }),
            "f.toml: s.num (line 4): is an integer, expected a string (accepted: euler, rk4)");
  EXPECT_EQ(ErrorOf([&] {
              in.Choice("s", "flt", {"euler", "rk4"});
            }),
            "f.toml: s.flt (line 5): is a float, expected a string (accepted: euler, rk4)");
  EXPECT_EQ(ErrorOf([&] {
              in.Choice("s", "none", {"euler", "rk4"});
            }),
            "f.toml: s.none: missing required key (accepted: euler, rk4)");
}

TEST(TomlInputStringTest, AnyStringIncludingEmpty) {
  const TomlInput in("[s]\na = \"x y\"\nb = \"\"\nc = 'lit\\n'\nd = 1\n", "f.toml");
  EXPECT_EQ(in.String("s", "a"), "x y");
  EXPECT_EQ(in.String("s", "b"), "");
  EXPECT_EQ(in.String("s", "c"), "lit\\n");  // a literal string keeps its backslash
  EXPECT_EQ(ErrorOf([&] { in.String("s", "d"); }),
            "f.toml: s.d (line 5): is an integer, expected a string");
  EXPECT_EQ(ErrorOf([&] { in.String("s", "e"); }),
            "f.toml: s.e: missing required key (accepted: a string)");
}

// ---------------------------------------------------------------------------------------------
// RejectUnknown and Has

const std::map<std::string, std::vector<std::string>> kLayout = {{"a", {"x", "y"}}, {"b", {"z"}}};

TEST(TomlInputRejectUnknownTest, KnownSectionsAndKeysPass) {
  EXPECT_NO_THROW(TomlInput("[a]\nx = 1\ny = 2\n[b]\nz = 3\n", "f.toml").RejectUnknown(kLayout));
  EXPECT_NO_THROW(TomlInput("[a]\nx = 1\n", "f.toml").RejectUnknown(kLayout));  // keys optional
  EXPECT_NO_THROW(TomlInput("", "f.toml").RejectUnknown(kLayout));
}

TEST(TomlInputRejectUnknownTest, UnknownSectionListsTheSections) {
  EXPECT_EQ(ErrorOf([&] { TomlInput("[a]\nx = 1\n\n[c]\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: c (line 4): unknown section (accepted: a, b)");
  // a key at the top level is a "section" that is not a table
  EXPECT_EQ(ErrorOf([&] { TomlInput("top = 1\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: top (line 1): unknown section (accepted: a, b)");
}

TEST(TomlInputRejectUnknownTest, UnknownKeyListsTheSectionsKeys) {
  EXPECT_EQ(ErrorOf([&] { TomlInput("[a]\nx = 1\nw = 2\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: a.w (line 3): unknown key (accepted: x, y)");
  // a key is looked up in its own section only
  EXPECT_EQ(ErrorOf([&] { TomlInput("[b]\nx = 1\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: b.x (line 2): unknown key (accepted: z)");
}

TEST(TomlInputRejectUnknownTest, KnownSectionThatIsNotATable) {
  EXPECT_EQ(ErrorOf([&] { TomlInput("a = 5\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: a (line 1): must be a table [a]");
  EXPECT_EQ(ErrorOf([&] { TomlInput("[[a]]\nx = 1\n", "f.toml").RejectUnknown(kLayout); }),
            "f.toml: a (line 1): must be a table [a]");
}

TEST(TomlInputHasTest, PresentKeysOnly) {
  const TomlInput in("flat = 1\n[a]\nx = 1\nsub = { k = 2 }\n", "f.toml");
  EXPECT_TRUE(in.Has("a", "x"));
  EXPECT_TRUE(in.Has("a", "sub"));
  EXPECT_FALSE(in.Has("a", "y"));
  EXPECT_FALSE(in.Has("b", "x"));     // no such section
  EXPECT_FALSE(in.Has("flat", "x"));  // section is not a table
  EXPECT_FALSE(in.Has("a", "k"));     // keys of nested tables are not keys of a
  EXPECT_EQ(in.Node("a", "y"), nullptr);
  ASSERT_NE(in.Node("a", "x"), nullptr);
  EXPECT_EQ(in.Node("a", "x")->value<int64_t>(), 1);
}

// ---------------------------------------------------------------------------------------------
// line numbers, syntax errors

TEST(TomlInputLineTest, LineOfEachNode) {
  const TomlInput in("# comment\n\n[s]\na = 1\n\n  b = 2 # trailing\n", "f.toml");
  EXPECT_EQ(TomlInput::Line(*in.Node("s", "a")), " (line 4)");
  EXPECT_EQ(TomlInput::Line(*in.Node("s", "b")), " (line 6)");
  ASSERT_NE(in.root().get("s"), nullptr);
  EXPECT_EQ(TomlInput::Line(*in.root().get("s")), " (line 3)");
  // a node that comes from no source has no line
  const toml::value<int64_t> made(3);
  EXPECT_EQ(TomlInput::Line(made), "");
}

TEST(TomlInputSyntaxTest, InvalidTomlNamesFileAndLine) {
  const std::string msg = ErrorOf([] { TomlInput("[s]\na = 1\nb = \n", "bad.toml"); });
  EXPECT_EQ(msg.rfind("bad.toml: line 3: TOML syntax error: ", 0), 0u) << msg;
  // a key defined twice is a syntax error at its second definition
  const std::string dup = ErrorOf([] { TomlInput("[s]\na = 1\n\na = 2\n", "dup.toml"); });
  EXPECT_EQ(dup.rfind("dup.toml: line 4: TOML syntax error: ", 0), 0u) << dup;
  // bytes that are not UTF-8
  const std::string utf = ErrorOf([] { TomlInput("[s]\na = \"\xff\"\n", "utf.toml"); });
  EXPECT_EQ(utf.rfind("utf.toml: line 2: TOML syntax error: ", 0), 0u) << utf;
}

TEST(TomlInputTest, RangeText) {
  EXPECT_EQ(RangeText("dt", 0.0, true, 10.0, "s"), "0 < dt <= 10 s");
  EXPECT_EQ(RangeText("k", -1.5, false, 2e6, ""), "-1.5 <= k <= 2000000");
  EXPECT_EQ(RangeText("k", 0.0, false, INFINITY, "m"), "0 <= k <= inf m");
}

// ---------------------------------------------------------------------------------------------
// FromFile

TEST(TomlInputFromFileTest, ReadsARegularFile) {
  const TempFolder dir;
  const std::string path = dir.Write("p.toml", "[s]\n\nk = 4.5\n");
  const TomlInput in = TomlInput::FromFile(path);
  EXPECT_EQ(in.name(), path);
  EXPECT_EQ(in.Number("s", "k", 0.0, false, 10.0, ""), 4.5);
  EXPECT_EQ(TomlInput::Line(*in.Node("s", "k")), " (line 3)");
}

TEST(TomlInputFromFileTest, MissingFile) {
  const TempFolder dir;
  const std::string path = dir.Path("absent.toml");
  EXPECT_EQ(
      ErrorOf([&] { TomlInput::FromFile(path); }),
      path + ": cannot open file: No such file or directory (accepted: a readable TOML text file)");
}

TEST(TomlInputFromFileTest, UnreadableFile) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads a file of mode 000";
  const TempFolder dir;
  const std::string path = dir.Write("locked.toml", "[s]\n");
  ASSERT_EQ(chmod(path.c_str(), 0), 0);
  EXPECT_EQ(ErrorOf([&] { TomlInput::FromFile(path); }),
            path + ": cannot open file: Permission denied (accepted: a readable TOML text file)");
}

TEST(TomlInputFromFileTest, FolderIsRefused) {
  const TempFolder dir;
  const std::string path = dir.Path("sub");
  std::filesystem::create_directory(path);
  EXPECT_EQ(ErrorOf([&] { TomlInput::FromFile(path); }),
            path + ": is a folder, not a file (accepted: a readable TOML text file)");
}

TEST(TomlInputFromFileTest, DevicesAreRefused) {
  // /dev/null would read as an empty, valid file and hide the user's mistake; /dev/zero never ends
  // (read whole it would fill the memory). /dev/zero is tried only once /dev/null was refused, so
  // that a reader that reads devices fails here instead of reading /dev/zero forever.
  const std::string msg = ErrorOf([] { TomlInput::FromFile("/dev/null"); });
  ASSERT_EQ(msg, "/dev/null: is not a regular file (accepted: a readable TOML text file)");
  EXPECT_EQ(ErrorOf([] { TomlInput::FromFile("/dev/zero"); }),
            "/dev/zero: is not a regular file (accepted: a readable TOML text file)");
}

TEST(TomlInputFromFileTest, FifoIsRefusedWithoutBeingRead) {
  // A writer thread offers a valid TOML text through the FIFO: if FromFile read the FIFO it would
  // get that text and return normally (the test fails, without waiting on any timeout). Refused,
  // FromFile never opens it, and the test itself opens the reading end afterwards to release the
  // writer.
  const TempFolder dir;
  const std::string path = dir.Path("pipe.toml");
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = open(path.c_str(), O_WRONLY);  // waits for a reader
    if (fd < 0) return;
    const std::string text = "[s]\nk = 1\n";
    (void)!write(fd, text.data(), text.size());
    close(fd);
  });
  std::string msg;
  try {
    TomlInput::FromFile(path);
  } catch (const InputError& e) {
    msg = e.what();
  }
  // releases a writer still waiting (O_NONBLOCK: a writer that is done is no partner to wait
  // for); closed after the writer is done, so that it never writes into a FIFO without a reader
  const int reader = open(path.c_str(), O_RDONLY | O_NONBLOCK);
  writer.join();
  if (reader >= 0) close(reader);
  EXPECT_EQ(msg, path + ": is not a regular file (accepted: a readable TOML text file)");
}

TEST(TomlInputFromFileTest, EmptyFileIsAnEmptyDocument) {
  // valid TOML (no keys): the reader accepts it and each required key is then missing by name
  const TempFolder dir;
  const std::string path = dir.Write("empty.toml", "");
  const TomlInput in = TomlInput::FromFile(path);
  EXPECT_TRUE(in.root().empty());
  EXPECT_NO_THROW(in.RejectUnknown(kLayout));
  EXPECT_EQ(ErrorOf([&] { in.Number("s", "k", 0.0, false, 1.0, ""); }),
            path + ": s.k: missing required key (accepted: 0 <= k <= 1)");
}

TEST(TomlInputFromFileTest, Utf8ByteOrderMarkIsSkipped) {
  // editors on Windows write EF BB BF first; TOML allows it and the lines are counted as without
  const TempFolder dir;
  const std::string path = dir.Write("bom.toml", "\xEF\xBB\xBF[s]\nk = 2\n");
  const TomlInput in = TomlInput::FromFile(path);
  EXPECT_EQ(in.Number("s", "k", 0.0, false, 10.0, ""), 2.0);
  EXPECT_EQ(TomlInput::Line(*in.Node("s", "k")), " (line 2)");
  EXPECT_NO_THROW(in.RejectUnknown({{"s", {"k"}}}));  // the mark is not part of a section name
}

TEST(TomlInputFromFileTest, InvalidTomlInAFileNamesThePathAndLine) {
  const TempFolder dir;
  const std::string path = dir.Write("bad.toml", "[s]\nk = 1\n[s\n");
  const std::string msg = ErrorOf([&] { TomlInput::FromFile(path); });
  EXPECT_EQ(msg.rfind(path + ": line 3: TOML syntax error: ", 0), 0u) << msg;
}

// ---- hostile texts and files: InputErrors with their line, never a crash ----
namespace hostile {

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
                                  {"f", "is a float"},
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

}  // namespace hostile

}  // namespace
}  // namespace stratosat
