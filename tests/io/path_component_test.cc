// scenario.name as one safe path component (src/io/path_component.h): the accepted and refused
// forms, and the scenario parser's message for a refused name.
#include "io/path_component.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/input_error.h"
#include "io/scenario.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

TEST(PathComponentTest, Accepted) {
  for (const std::string& name : std::vector<std::string>{
           "paper_orbit_change", "a", "run-2 (copy)", "x.y", "Bahnwechsel_\xc3\xa4", "a..", "a.b.",
           "a-b", "a~", "\xe8\xbd\xa8\xe9\x81\x93", "\xf0\x9f\x9b\xb0",
           std::string(kMaxPathComponent, 'n')}) {
    EXPECT_EQ(PathComponentProblem(name), "") << name;
  }
}

TEST(PathComponentTest, Refused) {
  struct Case {
    std::string name, problem;
  };
  const Case cases[] = {
      {"", "is empty"},
      {".", "is not a folder name"},
      {"..", "is not a folder name"},
      {"../escape", "contains '/'"},
      {"a/b", "contains '/'"},
      {"/abs", "contains '/'"},
      {"a\\b", "contains '\\'"},
      {"line\nbreak", "control character 0x0a"},
      {"tab\there", "control character 0x09"},
      {std::string("nul\0x", 5), "control character 0x00"},
      {"del\x7f", "control character 0x7f"},
      {"esc\x1b[31m", "control character 0x1b"},
      {".hidden", "starts with '.'"},
      {"..a", "starts with '.'"},
      {" lead", "starts with a space"},
      {"trail ", "ends with a space"},
      {std::string(kMaxPathComponent + 1, 'n'), "101 bytes long"},
      // C1 controls in UTF-8 (U+0085 next line, U+009B the one-character CSI)
      {"a\xc2\x85"
       "b",
       "control character 0x85"},
      {"a\xc2\x9b"
       "31m",
       "control character 0x9b"},
      // text that shows as other text: bidirectional overrides and isolates, line separators, BOM
      {"a\xe2\x80\xae"
       "gnp.exe",
       "invisible character U+202E"},
      {"a\xe2\x81\xa6"
       "b",
       "invisible character U+2066"},
      {"a\xe2\x80\x8f", "invisible character U+200F"},
      {"a\xe2\x80\xa8"
       "b",
       "invisible character U+2028"},
      {"\xef\xbb\xbf"
       "bom",
       "invisible character U+FEFF"},
      // bytes that are no UTF-8 (JSON and terminals cannot show them): a lone continuation byte,
      // a truncated sequence, an overlong '/', a surrogate, beyond U+10FFFF
      {"a\xff", "not valid UTF-8"},
      {"a\x80", "not valid UTF-8"},
      {"a\xc3", "not valid UTF-8"},
      {"a\xc0\xaf"
       "b",
       "not valid UTF-8"},
      {"a\xed\xa0\x80", "not valid UTF-8"},
      {"a\xf4\x90\x80\x80", "not valid UTF-8"},
      // read as an option by the commands the folder is given to, or as a home folder by a shell
      {"-rf", "starts with '-'"},
      {"--help", "starts with '-'"},
      {"~", "starts with '~'"},
      {"~root", "starts with '~'"},
  };
  for (const Case& c : cases) {
    const std::string why = PathComponentProblem(c.name);
    EXPECT_NE(why.find(c.problem), std::string::npos) << "\"" << c.name << "\": " << why;
  }
}

TEST(PathComponentTest, ScenarioNameRefusedWithFileKeyAndForm) {
  for (const std::string bad : {"..", "../../etc", "", "a/b", "x\\ny", ".hidden"}) {
    const std::string text =
        PaperScenarioText("name = \"paper_orbit_change\"", "name = \"" + bad + "\"");
    ASSERT_FALSE(text.empty());
    try {
      ParseScenario(text, "bad.toml", STRATOSAT_SOURCE_DIR);
      ADD_FAILURE() << "accepted name \"" << bad << "\"";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.toml: scenario.name (line "), std::string::npos) << msg;
      EXPECT_NE(msg.find("accepted: one folder name"), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace stratosat
