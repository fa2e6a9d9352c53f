// Level 2 of the hierarchical controller: tether angle beta -> desired sail force A_S^d.
//
// Xu & Huo (2014), eqs. (7)-(10). The design model of q1 = (x, y, z, alpha, beta) neglects the
// rudder force (b1 delta = 0) and takes the sail force along y, A_S ~ (0, A_S_bar, 0) since
// psi + beta_S ~ 0:
//   H1 q1'' + N1_bar(q1, q1') = b1_bar A_S_bar,                                          (eq. (8))
//   H1 = H(1:5, 1:5), N1_bar = n(1:5) - (A_B1, A_B2, 0, 0, 0), b1_bar = (0, 1, 0, 0, l cos(beta))
// (b1_bar is never printed; PAPER_ERRATA.md). With c = (0, 0, 0, 0, 1), beta'' = c^T q1'', and
//   A_S^d = (c^T H1^-1 N1_bar + Delta_2) / (c^T H1^-1 b1_bar),                          (eq. (10))
//   Delta_2 = beta_d'' + k_d2 (beta_d' - beta') + k_p2 (beta_d - beta),
// the design model's tether angle obeys eq. (11): beta_e'' + k_d2 beta_e' + k_p2 beta_e = 0.
// Variant (ControllerConfig::SailForceModel::kRudderReaction, ours): b1_bar scaled by the share
// 1 - x_OA / x_OR of the sail force that reaches the tether once the rudder holds the sail in yaw.
#ifndef STRATOSAT_CONTROL_TETHER_CONTROL_H_
#define STRATOSAT_CONTROL_TETHER_CONTROL_H_

#include <Eigen/Dense>

#include "analytic/lagrange_model.h"
#include "control/balloon_tracking.h"
#include "control/controller_config.h"

namespace stratosat {

using Vec5 = Eigen::Matrix<double, 5, 1>;

struct SailForceDemand {
  double delta2 = 0;         // Delta_2 [rad/s^2]
  double A_S_d = 0;          // desired sail side force [N]
  Vec5 q1dd = Vec5::Zero();  // the design model's q1'' under A_S^d (its "ideal inner-loop flow")
};

// model: the analytic model whose H and n are the design model's; air: the aerodynamic loads at
// (q, q') (only the balloon drag A_B is used); ref: level 1's output
SailForceDemand TetherControl(const LagrangeModel& model, const ControllerConfig& c, const Vec6& q,
                              const Vec6& qd, const AeroLoads& air, const TetherReference& ref);

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_TETHER_CONTROL_H_
