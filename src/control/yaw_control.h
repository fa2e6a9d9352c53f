// Level 4 of the hierarchical controller: sail yaw psi -> rudder deflection delta.
//
// Xu & Huo (2014), eq. (17), corrected (psi_d'' in place of psi''; PAPER_ERRATA.md). The psi row of
// the equations of motion is J_z psi'' + N2 = b2 delta with (errata, Q_psi)
//   N2 = -[x_OA (-A_S1 sin psi + A_S2 cos psi) + x_OR (-A_R1 sin psi + A_R2 cos psi) beta_S],
//   b2 = x_OR (-A_R1 sin psi + A_R2 cos psi)   (= -x_OR Q_S S_R C_RC cos(beta_S) > 0, x_OR < 0),
// so that
//   delta = (N2 + J_z [psi_d'' + k_d3 (psi_d' - psi') + k_p3 (psi_d - psi)]) / b2        (eq. (17))
// gives the closed loop psi_e'' + k_d3 psi_e' + k_p3 psi_e = 0 (eq. (18)), psi_e = psi_d - psi.
#ifndef STRATOSAT_CONTROL_YAW_CONTROL_H_
#define STRATOSAT_CONTROL_YAW_CONTROL_H_

#include "control/controller_config.h"
#include "control/sail_yaw_reference.h"
#include "model/aero.h"
#include "model/params.h"
#include "model/state.h"

namespace stratosat {

// aero: the measured aerodynamic loads at (q, q') (at any delta: A_S, A_R1, A_R2 and beta_S do
// not depend on it); returns the unclamped delta [rad]
double YawControl(const Params& p, const ControllerConfig& c, const Vec6& q, const Vec6& qd,
                  const AeroLoads& aero, const YawReference& ref);

// the rudder's authority b2 of eq. (17) [N m/rad], the divisor of the command: zero when the sail
// has no dynamic pressure (Q_S = 0), no rudder (S_R C_RC = 0), no arm (x_OR = 0) or the airflow is
// across the sail (cos(beta_S) = 0)
double YawAuthority(const Params& p, const Vec6& q, const AeroLoads& aero);

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_YAW_CONTROL_H_
