// Level 2, eqs. (8)-(10): A_S^d makes the design model's beta follow eq. (11).
#include "control/tether_control.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

TEST(TetherControlTest, DesignModelBetaFollowsEquation11) {
  const Params p = PaperParams();
  const LagrangeModel model(p);
  const ControllerConfig c;
  const State s = MidManeuverState();
  const TetherReference ref = BalloonTracking(p, c, Trajectory(), 4800, s.q, s.qd);
  const SailForceDemand d = TetherControl(model, c, s.q, s.qd, model.Aero(s.q, s.qd, 0.0), ref);
  // beta'' of the design flow equals Delta_2 = beta_d'' + k_d2 beta_e' + k_p2 beta_e, so the error
  // obeys beta_e'' + k_d2 beta_e' + k_p2 beta_e = 0; one 5x5 LDLT solve: a few ulps of |Delta_2|
  const double want = ref.beta_d_ddot + c.k_d2 * (ref.beta_d_dot - s.qd[kBeta]) +
                      c.k_p2 * (ref.beta_d - s.q[kBeta]);
  EXPECT_NEAR(d.q1dd[kBeta], want, 1e-12 * std::fabs(want));

  // the flow satisfies eq. (8) H1 q1'' + N1_bar = b1_bar A_S^d, checked with the model's own terms
  const Mat6 H = model.MassMatrix(s.q);
  Vec6 n = model.Bias(s.q, s.qd);
  const AeroLoads a = model.Aero(s.q, s.qd, 0.0);
  Vec5 N1 = n.head<5>();
  N1[kX] -= a.A_B[0];
  N1[kY] -= a.A_B[1];
  Vec5 b1 = Vec5::Zero();
  b1[kY] = 1;
  b1[kBeta] = p.l * std::cos(s.q[kBeta]);
  const Vec5 residual = H.topLeftCorner<5, 5>() * d.q1dd + N1 - b1 * d.A_S_d;
  // residual of a solve with entries up to I_e ~ 2e10 kg m^2: relative to the largest term
  const double scale =
      (H.topLeftCorner<5, 5>() * d.q1dd).cwiseAbs().maxCoeff() + N1.cwiseAbs().maxCoeff();
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * scale);
  std::cout << "A_S^d = " << d.A_S_d << " N, Delta_2 = " << d.delta2 << " rad/s^2\n";
}

TEST(TetherControlTest, SailForcePushesTetherTowardReference) {
  // beta above its reference and at rest: the demanded force must pull the sail back (negative y
  // force for beta > beta_d, since b1_bar's beta entry l cos(beta) is positive)
  const Params p = PaperParams();
  const LagrangeModel model(p);
  ControllerConfig c;
  c.feedforward = ControllerConfig::Feedforward::kNone;
  State s;
  s.q << 0, 0, -35000, 0, 0.01, 0;
  s.qd << p.V35, 0, 0, 0, 0, 0;
  TetherReference ref;  // beta_d = 0
  const SailForceDemand d = TetherControl(model, c, s.q, s.qd, model.Aero(s.q, s.qd, 0.0), ref);
  // gravity alone would already swing it back (K sin(beta)); the demand adds -k_p2 beta on top,
  // but as a force it must be smaller than the force that holds the tether at 0.01 rad statically
  const double hold = (p.m_T * p.g_T / 2 + p.m_S * p.g_S) * std::tan(0.01);
  EXPECT_LT(d.A_S_d, hold);
}

}  // namespace
}  // namespace stratosat
