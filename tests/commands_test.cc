// Tests of the CLI's subcommands as functions (src/commands.cc): the validation figures the
// `stratosat validate` command prints, and the open-loop run's CSV output and input checks.
#include "commands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "input_error.h"

namespace stratosat {
namespace {

const std::string kParamsPath = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";

namespace fs = std::filesystem;

// a fresh, uniquely named temporary folder, removed with everything in it when the object goes
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path_ =
        fs::temp_directory_path() / ("stratosat_commands_test_" + tag + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string f; std::getline(ss, f, sep);) out.push_back(f);
  return out;
}

TEST(CommandsTest, ValidationFiguresHasAllKeys) {
  const nlohmann::json j = ValidationFigures(kParamsPath);
  const char* keys[] = {"mass_matrix_max_rel_err", "mass_matrix_max_rel_err_operating",
                        "bias_max_rel_err",        "qacc_max_rel_err",
                        "open_loop_max_abs_dy_m",  "open_loop_max_abs_dbeta_rad",
                        "pendulum_period_rel_err", "energy_drift_rel"};
  for (const char* k : keys) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(j.contains(k));
    ASSERT_TRUE(j[k].is_number());
    const double v = j[k].get<double>();
    std::cout << "  " << k << " = " << v << "\n";
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);  // all are error magnitudes
  }
}

// the CSV header of RunOpenLoop, copied here on purpose: a change of the format must be deliberate
const char* kHeader =
    "t_s,x_m,y_m,z_m,alpha_rad,beta_rad,psi_rad,xd_mps,yd_mps,zd_mps,alphad_radps,betad_radps,"
    "psid_radps,delta_rad,beta_S_rad,V_S_mps,A_B1_N,A_B2_N,A_S1_N,A_S2_N,A_R1_N,A_R2_N";

void CheckOpenLoopCsv(const std::string& engine) {
  SCOPED_TRACE(engine);
  const TempDir tmp("run_" + engine);
  OpenLoopOptions o;
  o.params = kParamsPath;
  o.delta = 0.01;
  o.duration = 20.0;
  o.dt = 0.1;
  o.engine = engine;
  o.out = (tmp.path() / "out").string();
  ASSERT_EQ(RunOpenLoop(o), 0);
  // only the CSV: the atomic writer's temporary file is gone
  const std::vector<std::string> entries = Entries(o.out);
  ASSERT_EQ(entries.size(), 1u) << "left behind: " << ::testing::PrintToString(entries);
  EXPECT_EQ(entries[0], "timeseries.csv");
  const std::vector<std::string> lines = Lines(fs::path(o.out) / "timeseries.csv");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], kHeader);
  const size_t want_rows = static_cast<size_t>(std::lround(o.duration / o.dt)) + 1;  // t = 0 too
  std::cout << engine << ": " << lines.size() - 1 << " data rows (want " << want_rows << ")\n";
  EXPECT_EQ(lines.size() - 1, want_rows);
  const size_t columns = Split(kHeader, ',').size();
  for (size_t r = 1; r < lines.size(); ++r) {
    const std::vector<std::string> f = Split(lines[r], ',');
    ASSERT_EQ(f.size(), columns) << "row " << r;
    // time t = (r - 1) dt; the engine's time is t0 + k dt, the analytic k * dt: rounding only
    EXPECT_NEAR(std::stod(f[0]), (r - 1) * o.dt, 1e-12) << "row " << r;
    EXPECT_EQ(std::stod(f[13]), o.delta) << "row " << r;  // delta column, held constant
  }
}

TEST(CommandsTest, OpenLoopWritesCsvMuJoCo) { CheckOpenLoopCsv("mujoco"); }

TEST(CommandsTest, OpenLoopWritesCsvAnalytic) { CheckOpenLoopCsv("analytic"); }

// RunOpenLoop with bad options must throw InputError naming the option and write nothing
void ExpectRejected(const OpenLoopOptions& base, const std::string& option,
                    const std::string& tag) {
  SCOPED_TRACE(tag);
  const TempDir tmp("bad");
  OpenLoopOptions o = base;
  o.params = kParamsPath;
  o.out = tmp.path().string();  // an existing, empty folder: nothing may appear in it
  try {
    RunOpenLoop(o);
    ADD_FAILURE() << tag << ": no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::cout << "[" << tag << "] " << msg << "\n";
    EXPECT_NE(msg.find(option), std::string::npos) << msg;
  }
  EXPECT_TRUE(Entries(tmp.path()).empty()) << ::testing::PrintToString(Entries(tmp.path()));
  // and into a folder that does not exist yet: it is not created
  o.out = (tmp.path() / "new").string();
  EXPECT_THROW(RunOpenLoop(o), InputError);
  EXPECT_FALSE(fs::exists(o.out));
}

TEST(CommandsTest, BadDtRejectedWithoutOutput) {
  OpenLoopOptions o;
  o.duration = 1.0;
  for (double dt : {0.0, -0.1, 2.0, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    o.dt = dt;
    ExpectRejected(o, "--dt", "dt = " + std::to_string(dt));
  }
}

TEST(CommandsTest, UnknownEngineRejectedWithoutOutput) {
  OpenLoopOptions o;
  o.duration = 1.0;
  o.engine = "bullet";
  ExpectRejected(o, "--engine", "engine bullet");
}

}  // namespace
}  // namespace stratosat
