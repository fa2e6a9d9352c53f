// The hierarchical controller never turns a NaN or an infinity into a command: each level's
// undefined quantity is a ControllerError naming the quantity, the level and the time.
#include "control/controller_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/hierarchical_controller.h"
#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// the paper's initial state (Sec. 4): the sail meets the air at V35 - V20 = 25 m/s
State PaperInitial() {
  State s;
  s.q << 0, 1000, -35000, 0, 0, 0;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

// the ControllerError of one update (fails the test when there is none)
ControllerError FailureOf(HierarchicalController& c, double t, const State& s) {
  try {
    const double delta = c.Update(t, s);
    ADD_FAILURE() << "no ControllerError; delta = " << delta;
  } catch (const ControllerError& e) {
    std::cout << e.what() << "\n";
    return e;
  }
  return ControllerError(0, 0, "", 0, "");
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ControllerErrorTest, WellDefinedUpdateGivesAFiniteCommand) {
  // the control of the failures below: the committed parameters at the paper's initial state
  HierarchicalController c(PaperParams(), ControllerConfig{}, Trajectory{});
  const double delta = c.Update(0.0, PaperInitial());
  EXPECT_TRUE(std::isfinite(delta));
  EXPECT_NE(delta, 0.0);
  EXPECT_TRUE(std::isfinite(c.last().psi_d));
}

TEST(ControllerErrorTest, NoAirspeedAtTheSailIsALevel3Failure) {
  // the sail point moving with the 20 km wind (x' = V20): V_S = 0, Q_S = 0, and eq. (15) divides
  // by it. The controller used to return delta = 0 here, and the run went on as "completed".
  const Params p = PaperParams();
  HierarchicalController c(p, ControllerConfig{}, Trajectory{});
  State s = PaperInitial();
  s.qd[kX] = p.V20;
  const ControllerError e = FailureOf(c, 12.5, s);
  EXPECT_EQ(e.level, 3);
  EXPECT_EQ(e.quantity, "psi_d");
  EXPECT_EQ(e.t, 12.5);
  EXPECT_FALSE(std::isfinite(e.value));
  const std::string what = e.what();
  EXPECT_TRUE(Has(what, "controller failed at t = 12.5 s")) << what;
  EXPECT_TRUE(Has(what, "level 3 (sail yaw reference, eq. (15))")) << what;
  EXPECT_TRUE(Has(what, "psi_d = ")) << what;
  EXPECT_TRUE(Has(what, "V_S = 0 m/s")) << what;
  // what it computed is kept for the log: level 1 was fine, the rest is not a number
  EXPECT_EQ(c.last().t, 12.5);
  EXPECT_TRUE(std::isfinite(c.last().y_d));
  EXPECT_TRUE(std::isfinite(c.last().beta_d));
  EXPECT_FALSE(std::isfinite(c.last().psi_d));
  EXPECT_TRUE(std::isnan(c.last().delta));
  EXPECT_TRUE(std::isnan(c.last().delta_cmd));
}

TEST(ControllerErrorTest, NoSailDensityOrSlopeIsALevel3Failure) {
  for (double Params::*field : {&Params::rho_S, &Params::C_SC}) {
    Params p = PaperParams();
    p.*field = 0.0;
    HierarchicalController c(p, ControllerConfig{}, Trajectory{});
    const ControllerError e = FailureOf(c, 0.0, PaperInitial());
    EXPECT_EQ(e.level, 3);
    EXPECT_EQ(e.quantity, "psi_d");
  }
}

TEST(ControllerErrorTest, NoRudderAuthorityIsALevel4Failure) {
  // b2 = -x_OR Q_S S_R C_RC cos(beta_S) = 0: the command is infinite. Clamped to delta_max it would
  // have looked like a saturated rudder; it is a failure.
  for (double Params::*field : {&Params::S_R, &Params::C_RC, &Params::x_OR}) {
    Params p = PaperParams();
    p.*field = 0.0;
    HierarchicalController c(p, ControllerConfig{}, Trajectory{});
    const ControllerError e = FailureOf(c, 3.0, PaperInitial());
    EXPECT_EQ(e.level, 4);
    EXPECT_EQ(e.quantity, "delta");
    EXPECT_TRUE(Has(e.what(), "level 4 (yaw control, eq. (17))")) << e.what();
    EXPECT_TRUE(Has(e.what(), "rudder authority b2 = 0")) << e.what();
    EXPECT_TRUE(std::isfinite(c.last().psi_d));  // level 3 was fine
    EXPECT_TRUE(std::isnan(c.last().delta));
  }
}

TEST(ControllerErrorTest, NoNetSailForceIsALevel2Failure) {
  // the rudder-reaction design model with the sail's centre at the rudder's: share 1 - x_OA/x_OR =
  // 0, and eq. (10) divides by c^T H1^-1 b1 = 0
  Params p = PaperParams();
  p.x_OA = p.x_OR;
  ControllerConfig cfg;
  cfg.sail_force_model = ControllerConfig::SailForceModel::kRudderReaction;
  HierarchicalController c(p, cfg, Trajectory{});
  const ControllerError e = FailureOf(c, 0.0, PaperInitial());
  EXPECT_EQ(e.level, 2);
  EXPECT_EQ(e.quantity, "A_S^d");
}

TEST(ControllerErrorTest, OverflowingTrajectoryIsALevel1Failure) {
  // t_s = 1e-80 s: k = 10 / t_s = 1e81, and y_d'''' = A k^4 (...) overflows (1e324 > 1.8e308)
  Trajectory traj;
  traj.t_s = 1e-80;
  HierarchicalController c(PaperParams(), ControllerConfig{}, traj);
  const ControllerError e = FailureOf(c, 0.0, PaperInitial());
  EXPECT_EQ(e.level, 1);
  EXPECT_EQ(e.quantity, "y_d''''");
  EXPECT_TRUE(Has(e.what(), "t_s = 1e-80 s")) << e.what();
}

TEST(ControllerErrorTest, LevelNames) {
  EXPECT_EQ(ControllerError::LevelName(1), "level 1 (balloon tracking, eqs. (5)-(6))");
  EXPECT_EQ(ControllerError::LevelName(2), "level 2 (tether control, eq. (10))");
  EXPECT_EQ(ControllerError::LevelName(3), "level 3 (sail yaw reference, eq. (15))");
  EXPECT_EQ(ControllerError::LevelName(4), "level 4 (yaw control, eq. (17))");
  EXPECT_EQ(ControllerError::LevelName(7), "level 7");
}

}  // namespace
}  // namespace stratosat
