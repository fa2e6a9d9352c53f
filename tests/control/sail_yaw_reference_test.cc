// Level 3, eq. (15): psi_d and its derivatives ALONG THE DESIGN MODEL (PAPER_ERRATA.md, the trap).
#include "control/sail_yaw_reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// RK4 of the ideal inner-loop flow H1 q1'' + N1_bar = b1_bar A_S^d over [t, t + T] in n steps
State Flow(const LagrangeModel& model, const ControllerConfig& c, const Trajectory& traj, double t,
           State s, double T, int n) {
  const double h = T / n;
  auto f = [&](double tt, const State& x) {
    State d;
    d.q = x.qd;
    d.qd.setZero();
    d.qd.head<5>() = EvaluateDesignPoint(model, c, traj, tt, x.q, x.qd).demand.q1dd;
    d.q[kPsi] = 0;  // psi is not part of the flow
    return d;
  };
  auto axpy = [](const State& x, double a, const State& d) {
    State y;
    y.q = x.q + a * d.q;
    y.qd = x.qd + a * d.qd;
    return y;
  };
  for (int i = 0; i < n; ++i) {
    const double tt = t + i * h;
    const State k1 = f(tt, s), k2 = f(tt + h / 2, axpy(s, h / 2, k1)),
                k3 = f(tt + h / 2, axpy(s, h / 2, k2)), k4 = f(tt + h, axpy(s, h, k3));
    s.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    s.qd += h / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
  }
  return s;
}

TEST(SailYawReferenceTest, DerivativesMatchIntegratedDesignFlow) {
  const Params p = PaperParams();
  const LagrangeModel model(p);
  const ControllerConfig c;
  const Trajectory traj;
  const State s = MidManeuverState();
  const double t = 4800.0;
  const YawReference r = SailYawReference(model, c, traj, t, s.q, s.qd);
  // independent check: integrate the flow +-H with fine RK4 and difference psi_d along it;
  // H = 0.2 s against the flow's 5 s time constant gives O((H / 5 s)^2) ~ 2e-3 truncation
  const double H = 0.2;
  const State sp = Flow(model, c, traj, t, s, H, 40), sm = Flow(model, c, traj, t, s, -H, 40);
  const double pp = EvaluateDesignPoint(model, c, traj, t + H, sp.q, sp.qd).psi_d;
  const double pm = EvaluateDesignPoint(model, c, traj, t - H, sm.q, sm.qd).psi_d;
  const double fd1 = (pp - pm) / (2 * H), fd2 = (pp - 2 * r.psi_d + pm) / (H * H);
  std::cout << "psi_d " << r.psi_d << " psi_d' " << r.psi_d_dot << " (flow fd " << fd1
            << ") psi_d'' " << r.psi_d_ddot << " (flow fd " << fd2 << ")\n";
  EXPECT_NEAR(r.psi_d_dot, fd1, 1e-2 * std::fabs(fd1) + 1e-9);
  EXPECT_NEAR(r.psi_d_ddot, fd2, 2e-2 * std::fabs(fd2) + 1e-9);
}

TEST(SailYawReferenceTest, Equation15) {
  const Params p = PaperParams();
  const LagrangeModel model(p);
  const ControllerConfig c;
  const State s = MidManeuverState();
  const DesignPoint d = EvaluateDesignPoint(model, c, Trajectory(), 4800, s.q, s.qd);
  // eq. (15) inverts the sail's force law: turned to psi_d, the sail gets the demanded side force.
  // The oracle is the aerodynamic law itself (model/aero.h, what the engines apply) at the state
  // with psi = psi_d: its force A_S is perpendicular to the airflow, and its signed size along the
  // design model's direction, the airflow's left normal -(sin, -cos)(airflow angle) (= +y for an
  // airflow along +x), is A_S_bar = A_S^d
  State turned = s;
  turned.q[kPsi] = d.psi_d;
  const AeroLoads a = model.Aero(turned.q, turned.qd, 0);
  const double flow = std::atan2(a.b, a.a);
  const double side = -(a.A_S[0] * std::sin(flow) - a.A_S[1] * std::cos(flow));
  std::cout << "A_S^d = " << d.demand.A_S_d << " N; the sail at psi_d = " << d.psi_d << " rad gets "
            << side << " N\n";
  // a few operations on both sides (psi_d = flow + A_S^d / (C_SC Q_S S_S), then beta_S = psi_d's
  // offset from the flow again): rounding of the angles ~1e-16 rad against
  // beta_S = A_S^d / (C_SC Q_S S_S) ~ 0.4 rad here, so ~1e-15 relative; 1e-12 leaves a margin
  EXPECT_NEAR(side, d.demand.A_S_d, 1e-12 * std::fabs(d.demand.A_S_d));
  EXPECT_NEAR(a.A_S[0] * std::cos(flow) + a.A_S[1] * std::sin(flow), 0.0,
              1e-12 * std::fabs(d.demand.A_S_d));  // no component along the airflow
}

TEST(SailYawReferenceTest, NoFeedforwardGivesZeroDerivatives) {
  const Params p = PaperParams();
  ControllerConfig c;
  c.feedforward = ControllerConfig::Feedforward::kNone;
  const State s = MidManeuverState();
  const YawReference r = SailYawReference(LagrangeModel(p), c, Trajectory(), 4800, s.q, s.qd);
  EXPECT_EQ(r.psi_d_dot, 0);
  EXPECT_EQ(r.psi_d_ddot, 0);
}

}  // namespace
}  // namespace stratosat
