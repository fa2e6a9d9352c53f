// The controller object (Sec. 3): HierarchicalController::Update is the composition of the four
// levels, records what it computed in last(), clamps the command at delta_max and keeps no memory
// between updates (the time comes from the caller).
#include "control/hierarchical_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/balloon_tracking.h"
#include "control/sail_yaw_reference.h"
#include "control/tether_control.h"
#include "control/yaw_control.h"
#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

constexpr double kT = 4800.0;  // [s], the time of MidManeuverState

// MidManeuverState with the sail turned to its reference psi_d of configuration c (psi_d does not
// depend on psi): its enlarged yaw error would saturate the rudder, this state leaves the paper
// configuration's eq. (17) inside the range
State OnYawReference(const ControllerConfig& c = ControllerConfig()) {
  State s = MidManeuverState();
  const LagrangeModel model(PaperParams());
  s.q[kPsi] = SailYawReference(model, c, Trajectory(), kT, s.q, s.qd).psi_d;
  return s;
}

// the paper's configuration and the improved variants: Update must pass its config to every level
std::vector<ControllerConfig> Configs() {
  ControllerConfig paper, rod, no_ff;
  rod.tether_relation = ControllerConfig::TetherRelation::kRod;
  rod.sail_force_model = ControllerConfig::SailForceModel::kRudderReaction;
  no_ff.feedforward = ControllerConfig::Feedforward::kNone;
  return {paper, rod, no_ff};
}

TEST(HierarchicalControllerTest, UpdateIsTheCompositionOfTheFourLevels) {
  // an actuator wide enough that no command is clamped (clamping: the next test)
  Params p = PaperParams();
  p.delta_max = 100.0;
  const LagrangeModel model(p);
  const Trajectory traj;
  for (const ControllerConfig& c : Configs()) {
    SCOPED_TRACE(static_cast<int>(c.tether_relation) * 100 +
                 static_cast<int>(c.sail_force_model) * 10 + static_cast<int>(c.feedforward));
    const State s = OnYawReference(c);
    HierarchicalController ctrl(p, c, traj);
    const double delta = ctrl.Update(kT, s);
    // the levels called one by one, as hierarchical_controller.h lists them; the same operations
    // on the same numbers, so the results are the same doubles
    const TetherReference l1 = BalloonTracking(p, c, traj, kT, s.q, s.qd);
    const SailForceDemand l2 = TetherControl(model, c, s.q, s.qd, model.Aero(s.q, s.qd, 0.0), l1);
    const YawReference l3 = SailYawReference(model, c, traj, kT, s.q, s.qd);
    const double l4 = YawControl(p, c, s.q, s.qd, model.Aero(s.q, s.qd, 0.0), l3);
    const ControllerOutput& out = ctrl.last();
    std::cout << "y_d " << out.y_d << " m, beta_d " << out.beta_d << " rad, A_S^d " << out.A_S_d
              << " N, psi_d " << out.psi_d << " rad, delta " << out.delta << " rad\n";
    EXPECT_EQ(out.t, kT);
    EXPECT_EQ(out.y_d, traj.Eval(kT)[0]);
    EXPECT_EQ(out.y_d, l1.y_d);
    EXPECT_EQ(out.beta_d, l1.beta_d);
    EXPECT_EQ(out.A_S_d, l2.A_S_d);
    EXPECT_EQ(out.psi_d, l3.psi_d);
    EXPECT_EQ(out.delta_cmd, l4);
    // not clamped, and Update returns what last() says
    EXPECT_EQ(out.delta, l4);
    EXPECT_EQ(delta, out.delta);
    // the reference is the paper's maneuver at t: y_d = -500 tanh(4.8 - 5) + 500
    // = 500 (1 + tanh 0.2) = 500 * 1.1973753 = 598.6877 m by hand (7 digits: 1e-4 m)
    EXPECT_NEAR(out.y_d, 598.6877, 1e-4);
  }
}

TEST(HierarchicalControllerTest, ClampsAtDeltaMaxAndKeepsTheCommand) {
  const Trajectory traj;
  const ControllerConfig c;
  const Params& p = PaperParams();
  State s = OnYawReference();
  for (double yaw_error : {0.8, -0.8}) {
    SCOPED_TRACE(yaw_error);
    HierarchicalController ctrl(p, c, traj);
    // the sail yawed far from its reference: eq. (17) asks for more than the rudder can give
    s.q[kPsi] = OnYawReference().q[kPsi] - yaw_error;
    const double delta = ctrl.Update(kT, s);
    const ControllerOutput& out = ctrl.last();
    std::cout << "yaw error " << yaw_error << " rad: delta_cmd " << out.delta_cmd << " rad, delta "
              << out.delta << " rad (delta_max " << p.delta_max << ")\n";
    // a yaw error psi_d - psi > 0 asks for delta > 0 (x_OR < 0: delta > 0 turns the sail positive)
    EXPECT_GT(out.delta_cmd * yaw_error, 0.0);
    EXPECT_GT(std::fabs(out.delta_cmd), p.delta_max);
    // the unclamped command is the one eq. (17) gives, the applied one sits at the limit
    const LagrangeModel model(p);
    const YawReference ref = SailYawReference(model, c, traj, kT, s.q, s.qd);
    EXPECT_EQ(out.delta_cmd, YawControl(p, c, s.q, s.qd, model.Aero(s.q, s.qd, 0.0), ref));
    EXPECT_EQ(out.delta, std::copysign(p.delta_max, yaw_error));
    EXPECT_EQ(delta, out.delta);
  }
  // a narrower actuator clamps the mid-maneuver command itself: the limit is the parameter's
  const double cmd = HierarchicalController(p, c, traj).Update(kT, OnYawReference());
  ASSERT_LT(std::fabs(cmd), p.delta_max);  // unclamped with Table 1's actuator
  Params narrow = p;
  narrow.delta_max = 0.5 * std::fabs(cmd);
  HierarchicalController ctrl(narrow, c, traj);
  EXPECT_EQ(ctrl.Update(kT, OnYawReference()), std::copysign(narrow.delta_max, cmd));
  EXPECT_EQ(ctrl.last().delta_cmd, cmd);
}

TEST(HierarchicalControllerTest, TimeComesFromTheCallerAndNothingIsRemembered) {
  const Params& p = PaperParams();
  const ControllerConfig c;
  Trajectory traj;
  traj.P_A = 300.0;  // a different maneuver: the controller must use the one it was given
  const State s = MidManeuverState();
  HierarchicalController fresh(p, c, traj);
  EXPECT_EQ(fresh.trajectory().P_A, 300.0);
  const double at_t = fresh.Update(kT, s);
  const ControllerOutput first = fresh.last();
  EXPECT_EQ(first.y_d, traj.Eval(kT)[0]);

  // updates at other times and states in between, in any order, leave no trace: the same
  // (t, state) gives the same output, bit for bit (the feed-forward derivatives come from the
  // design model, never from differences of earlier updates)
  HierarchicalController used(p, c, traj);
  State other = s;
  other.q[kBeta] += 1e-3;
  other.qd[kPsi] = -0.01;
  used.Update(9000.0, other);
  used.Update(10.0, s);
  used.Update(kT + 0.1, other);
  EXPECT_EQ(used.Update(kT, s), at_t);
  EXPECT_EQ(used.last().t, first.t);
  EXPECT_EQ(used.last().y_d, first.y_d);
  EXPECT_EQ(used.last().beta_d, first.beta_d);
  EXPECT_EQ(used.last().psi_d, first.psi_d);
  EXPECT_EQ(used.last().A_S_d, first.A_S_d);
  EXPECT_EQ(used.last().delta_cmd, first.delta_cmd);

  // and last() follows the latest update: its time and the trajectory at that time
  used.Update(7000.0, s);
  EXPECT_EQ(used.last().t, 7000.0);
  EXPECT_EQ(used.last().y_d, traj.Eval(7000.0)[0]);
  EXPECT_NE(used.last().psi_d, first.psi_d);
}

}  // namespace
}  // namespace stratosat
