// Level 1, eqs. (5)-(6): beta_d and its feed-forward derivatives along the ideal outer loop.
#include "control/balloon_tracking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// the ideal outer loop: y'' = y_d'' + k_d1 e' + k_p1 e with x' held; integrates (y, y') by RK4
void IdealOuterLoop(const ControllerConfig& c, const Trajectory& traj, double t0, double dt,
                    Vec6& q, Vec6& qd) {
  auto acc = [&](double t, double y, double v) {
    const auto yd = traj.Eval(t);
    return yd[2] + c.k_d1 * (yd[1] - v) + c.k_p1 * (yd[0] - y);
  };
  const double y = q[kY], v = qd[kY];
  const double k1y = v, k1v = acc(t0, y, v);
  const double k2y = v + dt / 2 * k1v, k2v = acc(t0 + dt / 2, y + dt / 2 * k1y, v + dt / 2 * k1v);
  const double k3y = v + dt / 2 * k2v, k3v = acc(t0 + dt / 2, y + dt / 2 * k2y, v + dt / 2 * k2v);
  const double k4y = v + dt * k3v, k4v = acc(t0 + dt, y + dt * k3y, v + dt * k3v);
  q[kY] = y + dt / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
  qd[kY] = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
}

TEST(BalloonTrackingTest, FeedforwardDerivativesAlongIdealOuterLoop) {
  const Params p = PaperParams();
  const ControllerConfig c;
  const Trajectory traj;
  const State s = MidManeuverState();
  const double t = 4800.0, h = 2.0;  // [s]: the outer loop's time scale is 1 / 0.01 = 100 s
  Vec6 qp = s.q, qdp = s.qd, qm = s.q, qdm = s.qd;
  IdealOuterLoop(c, traj, t, h, qp, qdp);
  IdealOuterLoop(c, traj, t, -h, qm, qdm);
  const TetherReference r0 = BalloonTracking(p, c, traj, t, s.q, s.qd);
  const TetherReference rp = BalloonTracking(p, c, traj, t + h, qp, qdp);
  const TetherReference rm = BalloonTracking(p, c, traj, t - h, qm, qdm);
  const double fd1 = (rp.beta_d - rm.beta_d) / (2 * h);
  const double fd2 = (rp.beta_d - 2 * r0.beta_d + rm.beta_d) / (h * h);
  std::cout << "beta_d " << r0.beta_d << " beta_d' " << r0.beta_d_dot << " (fd " << fd1
            << ") beta_d'' " << r0.beta_d_ddot << " (fd " << fd2 << ")\n";
  // central differences: truncation (h / 100 s)^2 / 6 ~ 1e-4 relative; the drag's x'' is held in
  // both (the closed form's stated approximation), so the two must agree to that order
  EXPECT_NEAR(r0.beta_d_dot, fd1, 1e-3 * std::fabs(r0.beta_d_dot));
  EXPECT_NEAR(r0.beta_d_ddot, fd2, 1e-2 * std::fabs(r0.beta_d_ddot));
}

TEST(BalloonTrackingTest, SignAndPaperVersusRod) {
  const Params p = PaperParams();
  ControllerConfig c;
  Trajectory traj;
  traj.kind = Trajectory::Kind::kConstant;
  traj.P_A = 0.0;
  State s;  // balloon 100 m south of a constant orbit, at rest relative to the wind
  s.q << 0, 100, -35000, 0, 0, 0;
  s.qd << p.V35, 0, 0, 0, 0, 0;
  const TetherReference r = BalloonTracking(p, c, traj, 0, s.q, s.qd);
  // y > y_d: the tether must pull north (T_y < 0), so the sail sits north of the balloon, beta < 0
  EXPECT_LT(r.beta_d, 0);
  // by hand, T_y = M k_p1 e exactly (no drag, no velocity error):
  //   T_y = (4430 + 2215) * 1e-4 * (-100) = -66.45 N,
  //   eq. (6) as printed: W = 22.5 * 9.718 + 90 * 9.740 = 1095.255 N,
  //     beta_d = atan(-66.45 / 1095.255) = atan(-0.06067080269) = -0.06059652468 rad;
  //   rod: W = 22.5 * 9.718 / 2 + 90 * 9.740 = 985.9275 N,
  //     beta_d = atan(-66.45 / 985.9275) = atan(-0.06739846490) = -0.06729668845 rad.
  // 1e-10 rad: the hand values' 10 digits (the double evaluation is ~1e-17 rad off)
  EXPECT_NEAR(r.beta_d, -0.06059652468, 1e-10);
  c.tether_relation = ControllerConfig::TetherRelation::kRod;
  EXPECT_NEAR(BalloonTracking(p, c, traj, 0, s.q, s.qd).beta_d, -0.06729668845, 1e-10);
}

// The balloon drifting with the wind up to a vanishing airspeed V (a lateral velocity of 1e-300
// m/s, say): f' and f'' of the drag are finite and continuous in V. The direct forms divide by V
// and V^3, which underflow below ~1e-103 m/s and gave 0 / 0 = NaN: a "controller failure" of a
// well-defined law at a valid state.
TEST(BalloonTrackingTest, DragDerivativesAtAVanishingAirspeed) {
  const Params p = PaperParams();
  const ControllerConfig c;
  const Trajectory traj;
  auto at = [&](double v) {
    State s = MidManeuverState();
    s.qd[kX] = p.V35;  // u = 0: the balloon drifts with the wind
    s.qd[kY] = v;
    return BalloonTracking(p, c, traj, 4800.0, s.q, s.qd);
  };
  // with u = 0, f' = -2 k |v| and f'' = -2 k sign(v) for every v != 0: the references at any
  // small |v| are those at |v| = 1e-50 m/s (the direct forms, no underflow there) up to the
  // terms in v itself (k |v| / M < 1e-50 m/s^2) and rounding (1e-12 relative is ~1e4 ulps)
  for (double v : {1e-300, 1e-250, 1e-200, 1e-150, 1e-110, 0.99e-100, 1.01e-100, 1e-90}) {
    for (double sign : {1.0, -1.0}) {
      const TetherReference r = at(sign * v), ref = at(sign * 1e-50);
      ASSERT_TRUE(std::isfinite(r.delta4) && std::isfinite(r.beta_d_ddot)) << sign * v;
      EXPECT_NEAR(r.delta3, ref.delta3, 1e-12 * std::fabs(ref.delta3)) << sign * v;
      EXPECT_NEAR(r.delta4, ref.delta4, 1e-12 * std::fabs(ref.delta4)) << sign * v;
      EXPECT_NEAR(r.beta_d_ddot, ref.beta_d_ddot, 1e-12 * std::fabs(ref.beta_d_ddot)) << sign * v;
    }
  }
}

TEST(BalloonTrackingTest, FeedforwardNoneZeroesDerivatives) {
  ControllerConfig c;
  c.feedforward = ControllerConfig::Feedforward::kNone;
  const State s = MidManeuverState();
  const TetherReference r = BalloonTracking(PaperParams(), c, Trajectory(), 4800, s.q, s.qd);
  EXPECT_EQ(r.beta_d_dot, 0);
  EXPECT_EQ(r.beta_d_ddot, 0);
}

}  // namespace
}  // namespace stratosat
