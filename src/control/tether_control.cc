#include "control/tether_control.h"

#include <cmath>

namespace stratosat {

SailForceDemand TetherControl(const LagrangeModel& model, const ControllerConfig& c, const Vec6& q,
                              const Vec6& qd, const AeroLoads& air, const TetherReference& ref) {
  const Params& p = model.params();
  const Mat6 H = model.MassMatrix(q);
  const Vec6 n = model.Bias(q, qd);

  // eq. (8): H1, N1_bar, b1_bar
  const Eigen::Matrix<double, 5, 5> H1 = H.topLeftCorner<5, 5>();
  Vec5 N1 = n.head<5>();
  N1[kX] -= air.A_B[0];
  N1[kY] -= air.A_B[1];
  // b1_bar per unit sail force; with the rudder's reaction the tether end feels (1 - x_OA/x_OR) A_S
  const double share = c.sail_force_model == ControllerConfig::SailForceModel::kRudderReaction
                           ? 1.0 - p.x_OA / p.x_OR
                           : 1.0;
  Vec5 b1 = Vec5::Zero();
  b1[kY] = share;
  b1[kBeta] = share * p.l * std::cos(q[kBeta]);

  // eq. (10) with one factorization: c^T H1^-1 x = (H1^-1 x)[beta]
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(H1);
  const Vec5 Hinv_N1 = ldlt.solve(N1);
  const Vec5 Hinv_b1 = ldlt.solve(b1);
  SailForceDemand out;
  out.delta2 =
      ref.beta_d_ddot + c.k_d2 * (ref.beta_d_dot - qd[kBeta]) + c.k_p2 * (ref.beta_d - q[kBeta]);
  out.A_S_d = (Hinv_N1[kBeta] + out.delta2) / Hinv_b1[kBeta];
  out.q1dd = Hinv_b1 * out.A_S_d - Hinv_N1;
  return out;
}

}  // namespace stratosat
