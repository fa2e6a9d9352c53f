// The parameter and scenario values the hierarchical controller needs for its laws to be defined.
//
// Every division of the four levels and of the design model, and what keeps its divisor away from 0:
//   level 1 (balloon_tracking.h)  atan(M Delta_1 / W), D = M^2 Delta_1^2 + W^2: M = m_B + m' > 0 and
//                                 W = m_T g_T (/2) + m_S g_S > 0 by the parameter ranges (params.cc);
//                                 f'(v) = -k (u^2 + 2 v^2) / V_B: guarded, 0 when V_B = 0.
//                                 The trajectory's k = 10 / t_s: t_s > 0 by its range, and a few
//                                 control periods long (below).
//   level 2 (tether_control.h)    H1^-1 (LDLT): H1 is positive definite for every accepted mass and
//                                 length while |beta| < pi/2 (the run stops at 1.2 rad), and the
//                                 divisor c^T H1^-1 b1 = share l (M_T - M_e) / det > 0 at beta = 0;
//                                 share = 1 - x_OA / x_OR ("rudder_reaction") needs x_OR != 0 and
//                                 x_OA != x_OR (below).
//   level 3 (eq. (15))            A_S^d / (C_SC Q_S S_S), Q_S = rho_S V_S^2 / 2: rho_S, C_SC, S_S > 0,
//                                 and an airspeed V_S at the sail (below).
//   level 4 (eq. (17))            / b2, b2 = -x_OR Q_S S_R C_RC cos(beta_S): S_R, C_RC > 0, x_OR != 0,
//                                 and Q_S > 0 as for level 3. (cos(beta_S) = 0, the airflow across
//                                 the sail, is a state, not an input: the controller reports it.)
//   design model (lagrange_model) H^-1 (LDLT), positive definite as above with J_z > 0; no root.
// The parameter file accepts zeros for rho_S, C_SC, S_R, C_RC, x_OR and V35 = V20: valid physics in
// open loop (no sail or rudder force, no wind shear), meaningless for the controller, so these
// checks apply to closed-loop scenarios only. States the controller meets later (V_S -> 0 in flight,
// cos(beta_S) = 0) are reported by the controller itself (controller_error.h).
#ifndef STRATOSAT_CONTROL_CONTROLLER_PRECONDITIONS_H_
#define STRATOSAT_CONTROL_CONTROLLER_PRECONDITIONS_H_

#include <string>
#include <vector>

#include "control/controller_config.h"
#include "control/trajectory.h"
#include "model/params.h"
#include "model/state.h"

namespace stratosat {

// Smallest airspeed of the sail the controller is designed for [m/s], both in the steady drift
// (|V35 - V20|: the balloon drifts with the 35 km wind, the sail hangs below it) and at the initial
// state. Below 1 m/s the sail's dynamic pressure is < 1/625 of the paper's (25 m/s relative wind),
// and the airflow's direction is set by the sail's own motion (the maneuver moves the balloon
// sideways at up to 0.5 m/s in the paper's scenario) rather than by the wind shear, against the
// design model's assumption of an airflow along the sail, psi + beta_S ~ 0 (tether_control.h).
inline constexpr double kMinSailAirspeed = 1.0;

// Smallest share |1 - x_OA / x_OR| of the sail's force that reaches the tether when the rudder holds
// the sail in yaw (x_OA A_S + x_OR A_R = 0, so A_S + A_R = (1 - x_OA / x_OR) A_S): below 1% the
// sail and rudder together can barely push the tether sideways (holding it would take over 100
// times the sail force the lateral load needs; the paper's design has 0.8).
inline constexpr double kMinNetSailForceShare = 0.01;

// Shortest maneuver in control periods, t_s >= 100 dt: the tanh's time constant t_s / 10 then spans
// at least 10 controller updates, so y_d moves by at most 5% of the maneuver between two updates.
// The same for the feed-forward's central differences (ControllerConfig::fd_step = 0.01 s):
// t_s >= 100 fd_step = 1 s when they are used.
inline constexpr double kMinManeuverControlPeriods = 100.0;

// one value that makes the controller undefined or degenerate
struct ControllerProblem {
  enum class Source { kParams, kScenario };
  Source source;         // the file that holds the key
  std::string key;       // "section.key", e.g. "sail.rho_S" or "trajectory.t_s"
  std::string problem;   // what is wrong and which law it breaks
  std::string accepted;  // what would be accepted
};

// every problem of a closed-loop scenario (empty when the controller is well defined); dt: the
// control period [s]; initial: the initial state
std::vector<ControllerProblem> ControllerProblems(const Params& p, const ControllerConfig& c,
                                                  const Trajectory& traj, double dt,
                                                  const State& initial);

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_CONTROLLER_PRECONDITIONS_H_
