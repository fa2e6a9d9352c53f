#include "control/yaw_control.h"

#include <cmath>

namespace stratosat {

double YawControl(const Params& p, const ControllerConfig& c, const Vec6& q, const Vec6& qd,
                  const AeroLoads& aero, const YawReference& ref) {
  const double s = std::sin(q[kPsi]), co = std::cos(q[kPsi]);
  const double sail_arm = -aero.A_S[0] * s + aero.A_S[1] * co;  // per unit x_OA
  const double rudder_arm = -aero.A_R1 * s + aero.A_R2 * co;    // per unit x_OR and (delta+beta_S)
  const double N2 = -(p.x_OA * sail_arm + p.x_OR * rudder_arm * aero.beta_S);
  const double b2 = p.x_OR * rudder_arm;
  const double v =
      ref.psi_d_ddot + c.k_d3 * (ref.psi_d_dot - qd[kPsi]) + c.k_p3 * (ref.psi_d - q[kPsi]);
  return (N2 + p.J_z * v) / b2;
}

double YawAuthority(const Params& p, const Vec6& q, const AeroLoads& aero) {
  // b2 of YawControl, the same expression
  const double rudder_arm = -aero.A_R1 * std::sin(q[kPsi]) + aero.A_R2 * std::cos(q[kPsi]);
  return p.x_OR * rudder_arm;
}

}  // namespace stratosat
