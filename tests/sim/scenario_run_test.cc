// The paper scenario end to end: engine vs analytic closed loops, metric bands derived by hand, a
// golden summary, step convergence, divergence detection and reproducibility.
#include "sim/scenario_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "sim/interrupt.h"
#include "sim/run_scenario.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

constexpr double kDeg = M_PI / 180;

// runs a scenario with outputs into a temporary folder
RunResult RunTo(const Scenario& sc, const std::string& engine, const std::filesystem::path& dir) {
  RunOutput out;
  out.out_dir = dir.string();
  out.progress = false;
  out.overwrite = true;  // some tests run twice into one folder
  return RunScenario(sc, engine, out);
}

class PaperScenario : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(TempDir("paper"));
    summary_ =
        new nlohmann::json(RunTo(LoadScenario(PaperScenarioPath()), "mujoco", *dir_).summary);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete summary_;
  }
  static std::filesystem::path* dir_;
  static nlohmann::json* summary_;
};
std::filesystem::path* PaperScenario::dir_ = nullptr;
nlohmann::json* PaperScenario::summary_ = nullptr;

TEST(ScenarioRunTest, ClosedLoopEngineVersusAnalyticFullScenario) {
  // the same controller class drives both; same RK4 step, same control instants
  const Scenario sc = LoadScenario(PaperScenarioPath());
  ScenarioRun engine(sc, "mujoco"), analytic(sc, "analytic");
  double dy = 0, dbeta = 0, ddelta = 0;
  while (!engine.done()) {
    const Sample a = engine.Step(), b = analytic.Step();
    dy = std::max(dy, std::fabs(a.s.q[kY] - b.s.q[kY]));
    dbeta = std::max(dbeta, std::fabs(a.s.q[kBeta] - b.s.q[kBeta]));
    ddelta = std::max(ddelta, std::fabs(a.delta - b.delta));
  }
  std::cout << "10000 s closed loop, engine - analytic: max |dy| = " << dy
            << " m, max |dbeta| = " << dbeta << " rad, max |ddelta| = " << ddelta << " rad\n";
  // bounds of the controller issue; the pointwise agreement is ~1e-13 relative, and these bounds
  // leave room for its growth over 1e5 steps of a stable closed loop
  EXPECT_LE(dy, 1e-4);
  EXPECT_LE(dbeta, 1e-8);
  EXPECT_LE(ddelta, 1e-6);
}

// Bands derived by hand from Table 1 (not from our output):
//  * tracking: the paper reports "about 1 m"; our inner loops are the paper's laws, so the same
//  order:
//    0.3 m .. 3 m. At 10000 s y_d has nearly arrived (500 (1 - tanh 5) = 0.045 m to go): |e| < 0.1
//    m.
//  * beta: the peak lateral force is T_y = M y_d'' - A_B2 with max y_d'' = 500 k^2 (4 / 3^1.5) =
//    3.85e-4 m/s^2 (k = 1e-3 1/s) and |A_B2| <= k_B y'^2 = 13.74 * 0.5^2 = 3.4 N near the
//    maneuver's middle, so |T_y| ~ 3.4 .. 6 N and beta ~ atan(T_y / W) = 3.5e-3 .. 6e-3 rad (W =
//    985 N).
//  * rudder: the sail force that holds beta is |A_S| ~ |T_y| ~ 5 N, beta_S = A_S / (Q_S S_S 2 pi)
//  with
//    Q_S = 0.5 rho 25^2 = 2.64 Pa -> 0.05 rad; yaw balance x_OA A_S + x_OR A_R = 0 gives
//    delta + beta_S = -(x_OA / x_OR)(S_S / S_R) beta_S = -0.605 beta_S, delta = -1.6 beta_S ~ -4.6
//    deg: band -3 .. -8 deg after the first second (the initial yaw transient is excluded, as the
//    paper's figure does), and |beta_S + delta| ~ 0.6 beta_S well inside the paper's 10 deg range.
//  * altitude: with the exact balance the centre of inertia keeps its height, so the balloon moves
//  by
//    the tether geometry only, (M_e l / M_T) (1 - cos beta) ~ 225 m * beta^2 / 2 < 1 cm.
//  * alpha: driven only by the sail force's small x component: |alpha| << |beta|.
TEST_F(PaperScenario, MetricsInDerivedBands) {
  const nlohmann::json& s = *summary_;
  std::cout << s.dump(2) << "\n";
  EXPECT_TRUE(s["completed"].get<bool>());
  const double e = s["max_abs_tracking_error_m"];
  EXPECT_GT(e, 0.3);
  EXPECT_LT(e, 3.0);
  EXPECT_LT(std::fabs(s["final_tracking_error_m"].get<double>()), 0.1);
  const double beta = std::fabs(s["beta_peak_rad"].get<double>());
  EXPECT_GT(beta, 3.5e-3);
  EXPECT_LT(beta, 6e-3);
  const double rudder = s["rudder_peak_after_1s_deg"];
  EXPECT_LT(rudder, -3.0);
  EXPECT_GT(rudder, -8.0);
  EXPECT_TRUE(s["betaS_plus_delta_within_10deg"].get<bool>());
  const double dh = std::fabs(s["altitude_excursion_m"].get<double>());
  EXPECT_LT(dh, 0.01);
  // the geometric prediction for the peak beta, within 20% (beta and the peak altitude are not
  // reached at exactly the same instant)
  const double M_e_l_over_M_T = (22.5 / 2 + 90) * 15000 / (4430 + 22.5 + 90 + 2215);
  EXPECT_NEAR(dh, M_e_l_over_M_T * beta * beta / 2, 0.2 * dh);
  EXPECT_LT(std::fabs(s["alpha_peak_rad"].get<double>()), 0.1 * beta);
  const double psi = std::fabs(s["psi_peak_deg"].get<double>());
  EXPECT_GT(psi, 1.0);
  EXPECT_LT(psi, 10.0);
}

TEST_F(PaperScenario, GoldenSummary) {
  // guards against silent regressions: the run is deterministic, so the figures may change only by
  // what a different libm or compiler could do to them (1e-6 relative is far above that and far
  // below any physical or control change)
  std::ifstream in(std::string(STRATOSAT_SOURCE_DIR) +
                   "/tests/golden/paper_orbit_change_summary.json");
  ASSERT_TRUE(in) << "missing tests/golden/paper_orbit_change_summary.json";
  const nlohmann::json golden = nlohmann::json::parse(in);
  for (const char* key :
       {"max_abs_tracking_error_m", "final_tracking_error_m", "rudder_peak_deg",
        "rudder_peak_after_1s_deg", "max_abs_betaS_plus_delta_deg", "beta_peak_rad", "psi_peak_deg",
        "alpha_peak_rad", "altitude_excursion_m"}) {
    const double want = golden.at(key), got = summary_->at(key);
    EXPECT_NEAR(got, want, 1e-6 * std::fabs(want) + 1e-15) << key;
  }
}

TEST_F(PaperScenario, OutputsAreComplete) {
  const std::string csv = ReadText((*dir_ / "timeseries.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), TimeseriesHeader());
  // one row per second from 0 to 10000 s plus the header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10002);
  for (const auto& f : std::filesystem::directory_iterator(*dir_)) {
    EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();
  }
}

TEST(ScenarioRunTest, DefaultStepIsConverged) {
  // the analytic engine (identical to MuJoCo to 1e-12, above) at dt, dt/2, dt/4; the controller
  // updates once per step, so this also shows the sampled controller has converged
  Scenario sc = LoadScenario(PaperScenarioPath());
  double err[3], rudder[3];
  for (int i = 0; i < 3; ++i) {
    Scenario s = sc;
    s.dt = sc.dt / (1 << i);
    const auto dir = TempDir("conv");
    const nlohmann::json j = RunTo(s, "analytic", dir).summary;
    std::filesystem::remove_all(dir);
    err[i] = j["max_abs_tracking_error_m"];
    rudder[i] = j["rudder_peak_after_1s_deg"];
    std::cout << "dt = " << s.dt << ": max |e| = " << err[i] << " m, rudder peak " << rudder[i]
              << " deg\n";
  }
  // a converged step: halving it changes the figures by far less than the figures themselves
  // (1e-3 relative), and the changes shrink with the step
  EXPECT_LT(std::fabs(err[0] - err[2]), 1e-3 * err[2]);
  EXPECT_LT(std::fabs(rudder[0] - rudder[2]), 1e-3 * std::fabs(rudder[2]));
  EXPECT_LE(std::fabs(err[1] - err[2]), std::fabs(err[0] - err[2]) + 1e-12);
}

TEST(ScenarioRunTest, NoFeedforwardIsStable) {
  // PAPER_ERRATA.md: with all feed-forward derivatives zero the loop is stable. It also says this
  // tracks worse; with eq. (6) as printed it does not (README, "Paper comparison"): eq. (6)'s
  // beta_d is biased (next test), the outer loop never runs ideally, and the feed-forward
  // derivatives taken along the ideal loops anticipate a return that does not come. Both stay
  // within the band.
  Scenario sc = LoadScenario(PaperScenarioPath());
  const auto dir = TempDir("noff");
  const double with_ff = RunTo(sc, "analytic", dir).summary["max_abs_tracking_error_m"];
  sc.controller.feedforward = ControllerConfig::Feedforward::kNone;
  const nlohmann::json j = RunTo(sc, "analytic", dir).summary;
  std::filesystem::remove_all(dir);
  const double without = j["max_abs_tracking_error_m"];
  std::cout << "max |e| with feed-forward " << with_ff << " m, without " << without << " m\n";
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_GT(without, 0.3);
  EXPECT_LT(without, 3.0);
}

TEST(ScenarioRunTest, RodRelationRemovesMostOfThePaperTrackingError) {
  // eq. (6) takes the tether's vertical force as m_T g_T + m_S g_S (a massless string); the rigid
  // rod's statics give m_T g_T / 2 + m_S g_S, 11% less, so with eq. (6) beta_d is 11% short of what
  // the lateral force needs and the outer loop must make up for it with a tracking error. The rod
  // relation removes that bias: expect at least a 5x smaller error; with it the feed-forward helps.
  Scenario sc = LoadScenario(PaperScenarioPath());
  const auto dir = TempDir("rod");
  const double paper = RunTo(sc, "analytic", dir).summary["max_abs_tracking_error_m"];
  sc.controller.tether_relation = ControllerConfig::TetherRelation::kRod;
  const double rod = RunTo(sc, "analytic", dir).summary["max_abs_tracking_error_m"];
  sc.controller.feedforward = ControllerConfig::Feedforward::kNone;
  const double rod_no_ff = RunTo(sc, "analytic", dir).summary["max_abs_tracking_error_m"];
  const Scenario improved =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/improved_orbit_change.toml");
  const nlohmann::json imp = RunTo(improved, "analytic", dir).summary;
  std::filesystem::remove_all(dir);
  std::cout << "max |e|: paper relation " << paper << " m, rod " << rod << " m, rod without "
            << "feed-forward " << rod_no_ff << " m, improved scenario "
            << imp["max_abs_tracking_error_m"] << " m\n";
  EXPECT_LT(rod, paper / 5);
  EXPECT_LT(rod, rod_no_ff);
  EXPECT_LT(imp["max_abs_tracking_error_m"].get<double>(), paper / 5);
  EXPECT_TRUE(imp["completed"].get<bool>());
}

TEST(ScenarioRunTest, DivergenceStopsWithTimeAndKeepsRows) {
  // twice the buoyancy: the balloon climbs at ~6.5 m/s^2 and leaves the 60 km bound after ~90 s
  const auto dir = TempDir("diverge");
  std::string params = ReadText(std::string(STRATOSAT_MODELS_DIR) + "/params.toml");
  params.replace(params.find("B = \"balance\""), 13, "B = 88000.0");
  std::ofstream(dir / "params.toml") << params;
  std::string text = PaperScenarioText();
  const std::string abs = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";
  text.replace(text.find(abs), abs.size(), (dir / "params.toml").string());
  const Scenario sc = LoadScenario(WriteScenario(dir, text));
  const RunResult r = RunTo(sc, "mujoco", dir / "out");
  std::cout << r.summary.dump(2) << "\n";
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.summary["status"], "diverged");
  EXPECT_TRUE(r.summary.contains("failure_time_s"));
  EXPECT_NE(r.summary["error"].get<std::string>().find("diverged at t ="), std::string::npos);
  EXPECT_NE(r.summary["error"].get<std::string>().find("altitude"), std::string::npos);
  EXPECT_GT(r.summary["failure_time_s"].get<double>(), 50.0);
  EXPECT_LT(r.summary["failure_time_s"].get<double>(), 200.0);
  const std::string csv = ReadText((dir / "out" / "timeseries.csv").string());
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1);  // the rows so far are kept
  std::filesystem::remove_all(dir);
}

TEST(ScenarioRunTest, BitIdenticalRerunsAndThreads) {
  Scenario a = LoadScenario(PaperScenarioPath());
  a.duration = 300;
  Scenario b = a;
  b.trajectory.P_B = 500;  // a different maneuver
  const auto dir = TempDir("repro");
  RunTo(a, "mujoco", dir / "a1");
  RunTo(a, "mujoco", dir / "a2");
  RunTo(b, "mujoco", dir / "b1");
  std::thread ta([&] { RunTo(a, "mujoco", dir / "a3"); });
  std::thread tb([&] { RunTo(b, "mujoco", dir / "b3"); });
  ta.join();
  tb.join();
  const std::string a1 = ReadText((dir / "a1" / "timeseries.csv").string());
  EXPECT_EQ(a1, ReadText((dir / "a2" / "timeseries.csv").string()));
  EXPECT_EQ(a1, ReadText((dir / "a3" / "timeseries.csv").string()));
  EXPECT_EQ(ReadText((dir / "b1" / "timeseries.csv").string()),
            ReadText((dir / "b3" / "timeseries.csv").string()));
  EXPECT_NE(a1, ReadText((dir / "b1" / "timeseries.csv").string()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
