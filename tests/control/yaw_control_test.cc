// Level 4, eq. (17): on the design model the yaw error obeys
//   psi_e'' + k_d3 psi_e' + k_p3 psi_e = 0.
#include "control/yaw_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/lagrange_model.h"
#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

TEST(YawControlTest, ClosedYawLoopOnTheModel) {
  const Params p = PaperParams();
  const LagrangeModel model(p);
  const ControllerConfig c;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20; ++k) {
    State s = MidManeuverState();
    s.q[kPsi] = 0.1 * u(rng);
    s.qd[kPsi] = 0.05 * u(rng);
    YawReference r;
    r.psi_d = 0.05 * u(rng);
    r.psi_d_dot = 0.01 * u(rng);
    r.psi_d_ddot = 0.001 * u(rng);
    const AeroLoads a = model.Aero(s.q, s.qd, 0.0);
    const double delta = YawControl(p, c, s.q, s.qd, a, r);
    // the psi row of the full model is decoupled (h_i6 = 0, n6 = 0): psi'' = Q_psi(delta) / J_z
    const double psi_dd = model.Acceleration(s.q, s.qd, delta)[kPsi];
    const double e = r.psi_d - s.q[kPsi], e_dot = r.psi_d_dot - s.qd[kPsi];
    const double e_dd = r.psi_d_ddot - psi_dd;
    // e'' + k_d3 e' + k_p3 e = 0 up to the 6x6 solve's rounding relative to the terms' size
    const double scale = std::fabs(c.k_p3 * e) + std::fabs(c.k_d3 * e_dot) + std::fabs(psi_dd);
    EXPECT_NEAR(e_dd + c.k_d3 * e_dot + c.k_p3 * e, 0.0, 1e-10 * scale) << "state " << k;
  }
}

TEST(YawControlTest, PositiveDeflectionTurnsTheSailPositive) {
  // x_OR < 0: delta > 0 gives a positive yaw moment (PAPER_ERRATA.md, "Conventions")
  const Params p = PaperParams();
  const LagrangeModel model(p);
  State s = MidManeuverState();
  s.q[kPsi] = std::atan2(model.Aero(s.q, s.qd, 0).b, model.Aero(s.q, s.qd, 0).a);  // beta_S = 0
  s.qd[kPsi] = 0;
  EXPECT_GT(model.Acceleration(s.q, s.qd, 0.01)[kPsi], 0);
  EXPECT_LT(model.Acceleration(s.q, s.qd, -0.01)[kPsi], 0);
}

}  // namespace
}  // namespace stratosat
