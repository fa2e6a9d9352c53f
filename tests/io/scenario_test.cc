// Scenario files: the paper's scenario reads as Sec. 4 says; bad files give clear errors.
#include "io/scenario.h"

#include <gtest/gtest.h>

#include "io/input_error.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

TEST(ScenarioTest, PaperScenarioIsSection4) {
  const Scenario s = LoadScenario(PaperScenarioPath());
  EXPECT_EQ(s.name, "paper_orbit_change");
  EXPECT_EQ(s.initial.q[kY], 1000.0);
  EXPECT_EQ(s.initial.q[kZ], -35000.0);
  EXPECT_EQ(s.initial.qd[kX], 30.0);
  EXPECT_EQ(s.trajectory.kind, Trajectory::Kind::kTanh);
  EXPECT_EQ(s.trajectory.P_A, 1000.0);
  EXPECT_EQ(s.trajectory.P_B, 0.0);
  EXPECT_EQ(s.trajectory.t_s, 10000.0);
  EXPECT_EQ(s.duration, 10000.0);
  EXPECT_EQ(s.dt, 0.1);
  EXPECT_FALSE(s.open_loop);
  EXPECT_EQ(s.controller.k_d1, 0.02);
  EXPECT_EQ(s.controller.k_p1, 1e-4);
  EXPECT_EQ(s.controller.k_d2, 0.4);
  EXPECT_EQ(s.controller.k_p2, 0.04);
  EXPECT_EQ(s.controller.k_d3, 4.0);
  EXPECT_EQ(s.controller.k_p3, 4.0);
  EXPECT_EQ(s.controller.tether_relation, ControllerConfig::TetherRelation::kPaper);
  EXPECT_TRUE(s.params.B_is_balance);
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;  // must appear in the message
};

class ScenarioBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBadInput, ClearError) {
  const BadCase& c = GetParam();
  const std::string text = PaperScenarioText(c.from, c.to);
  ASSERT_FALSE(text.empty()) << "case text not found: " << c.from;
  const auto dir = TempDir("scenario");
  const std::string path = WriteScenario(dir, text);
  try {
    LoadScenario(path);
    FAIL() << c.name << ": no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Table, ScenarioBadInput,
    ::testing::Values(
        BadCase{"syntax", "dt = 0.1", "dt = = 0.1", "line"},
        BadCase{"unknown_key", "dt = 0.1", "dtt = 0.1", "simulation.dtt"},
        BadCase{"unknown_section", "[output]", "[outputs]", "outputs"},
        BadCase{"missing_key", "duration = 10000.0", "", "simulation.duration"},
        BadCase{"dt_zero", "dt = 0.1", "dt = 0.0", "simulation.dt"},
        BadCase{"dt_negative", "dt = 0.1", "dt = -0.1", "simulation.dt"},
        BadCase{"dt_too_large", "dt = 0.1", "dt = 2.0", "simulation.dt"},
        BadCase{"duration_negative", "duration = 10000.0", "duration = -5.0",
                "simulation.duration"},
        BadCase{"duration_nan", "duration = 10000.0", "duration = nan", "simulation.duration"},
        BadCase{"dt_inf", "dt = 0.1", "dt = inf", "simulation.dt"},
        BadCase{"integrator", "integrator = \"RK4\"", "integrator = \"RK45\"",
                "simulation.integrator"},
        BadCase{"engine", "engine = \"mujoco\"", "engine = \"bullet\"", "simulation.engine"},
        BadCase{"analytic_euler", "integrator = \"RK4\"   # \"RK4\" (both engines)",
                "engine_x = 1\nintegrator = \"Euler\"   #", "simulation.engine_x"},
        BadCase{"wrong_type", "y = 1000.0", "y = \"south\"", "initial.y"},
        BadCase{"beta_out_of_range", "beta = 0.0", "beta = 1.5", "initial.beta"},
        BadCase{"above_atmosphere", "z = -35000.0", "z = -90000.0", "initial.z"},
        BadCase{"sail_underground", "z = -35000.0", "z = -10000.0", "initial.z"},
        BadCase{"trajectory_kind", "kind = \"tanh\"", "kind = \"sine\"", "trajectory.kind"},
        BadCase{"t_s_zero", "t_s = 10000.0", "t_s = 0.0", "trajectory.t_s"},
        BadCase{"negative_gain", "k_p3 = 4.0", "k_p3 = -4.0", "controller.k_p3"},
        BadCase{"controller_kind", "kind = \"hierarchical\"", "kind = \"pid\"", "controller.kind"},
        BadCase{"tether_relation", "tether_relation = \"paper\"", "tether_relation = \"string\"",
                "controller.tether_relation"},
        BadCase{"sample_interval", "sample_interval = 1.0", "sample_interval = 0.0",
                "output.sample_interval"},
        BadCase{"params_missing", "name = \"paper_orbit_change\"", "name = \"x\"\nparams_x = 1",
                "scenario.params_x"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(ScenarioTest, MissingParamsFileNamesIt) {
  const auto dir = TempDir("scenario");
  std::string text = PaperScenarioText();
  const std::string abs = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";
  text.replace(text.find(abs), abs.size(), "/nonexistent/params.toml");
  try {
    LoadScenario(WriteScenario(dir, text));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/params.toml"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(ScenarioTest, AnalyticEngineNeedsRk4) {
  const auto dir = TempDir("scenario");
  std::string text = PaperScenarioText("integrator = \"RK4\"", "integrator = \"Euler\"");
  text.replace(text.find("engine = \"mujoco\""), 17, "engine = \"analytic\"");
  EXPECT_THROW(LoadScenario(WriteScenario(dir, text)), InputError);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioTest, MissingFileAndFolder) {
  EXPECT_THROW(LoadScenario("/nonexistent/scenario.toml"), InputError);
  EXPECT_THROW(LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios"), InputError);
}

}  // namespace
}  // namespace stratosat
