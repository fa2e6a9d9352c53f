#include "control/hierarchical_controller.h"

#include <algorithm>
#include <cmath>

#include "control/yaw_control.h"

namespace stratosat {

HierarchicalController::HierarchicalController(const Params& p, const ControllerConfig& c,
                                               const Trajectory& traj)
    : design_(p), config_(c), traj_(traj) {}

double HierarchicalController::Update(double t, const State& s) {
  const Params& p = design_.params();
  const YawReference ref = SailYawReference(design_, config_, traj_, t, s.q, s.qd);
  const AeroLoads aero = design_.Aero(s.q, s.qd, 0.0);
  double cmd = YawControl(p, config_, s.q, s.qd, aero, ref);
  if (std::isnan(cmd)) cmd = 0.0;  // no airspeed at the sail: the rudder has no authority
  last_.t = t;
  last_.y_d = ref.point.ref.y_d;
  last_.beta_d = ref.point.ref.beta_d;
  last_.psi_d = ref.psi_d;
  last_.A_S_d = ref.point.demand.A_S_d;
  last_.delta_cmd = cmd;
  last_.delta = std::clamp(cmd, -p.delta_max, p.delta_max);
  return last_.delta;
}

}  // namespace stratosat
