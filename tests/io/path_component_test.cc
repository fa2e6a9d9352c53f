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
