// MJCF of the stratospheric satellite, generated from the parameter file (one source of truth).
//
// Kinematic tree (MuJoCo world frame W: x east, y north, z up; see frames.h):
//   world
//   └─ balloon   slide balloon_x, balloon_y, balloon_z   (qpos = paper x, y, z; armature = m')
//      └─ tether hinge tether_alpha, tether_beta          (qpos = paper alpha, beta)
//         └─ sail_gimbal (at the tether's lower end O_S; carries the sail's mass m_S)
//            │    hinge sail_level_beta  = beta   } joint equality constraints: they undo the
//            │    hinge sail_level_alpha = alpha  } tether's tilt, so the sail stays vertical
//            └─ sail (at O_S; carries J_z and the sail's shape)
//                 hinge sail_yaw                     (qpos = paper psi, about the world vertical)
// MuJoCo has nq = nv = 8; the paper's q = [x, y, z, alpha, beta, psi] is qpos[0, 1, 2, 3, 4, 7].
//
// Why this tree (option (i) of the foundation issue): a yaw hinge about the tether's own axis is
// not the paper's sail (it couples psi with alpha by -J_z sin(beta)). Two exact trees exist: this
// one, and a decoupled yaw body away from the tether. We keep the sail body where the sail is, so
// the model opened on its own in MuJoCo's viewer shows balloon, tether and sail connected as the
// real system is, and the rendered sail is the simulated sail; the price is two constrained DOFs.
//
// Gravity is off in the model (per-body gravity g_B, g_T, g_S is applied by force_callbacks),
// contacts are off, and no geom carries mass: every inertia is an explicit <inertial>.
#ifndef STRATOSAT_MUJOCO_MJCF_BUILDER_H_
#define STRATOSAT_MUJOCO_MJCF_BUILDER_H_

#include <string>

#include "model/params.h"

namespace stratosat {

// names shared by the builder and the code that checks a loaded model (engine_model.cc)
namespace mjcf_names {
inline constexpr const char* kBalloon = "balloon";
inline constexpr const char* kTether = "tether";
inline constexpr const char* kSailGimbal = "sail_gimbal";
inline constexpr const char* kSail = "sail";
inline constexpr const char* kBalloonX = "balloon_x";
inline constexpr const char* kBalloonY = "balloon_y";
inline constexpr const char* kBalloonZ = "balloon_z";
inline constexpr const char* kAlpha = "tether_alpha";
inline constexpr const char* kBeta = "tether_beta";
inline constexpr const char* kLevelBeta = "sail_level_beta";
inline constexpr const char* kLevelAlpha = "sail_level_alpha";
inline constexpr const char* kYaw = "sail_yaw";
inline constexpr const char* kRudder = "rudder";
}  // namespace mjcf_names

// mass of the yaw body [kg]: MuJoCo needs a positive mass on every moving body; the gimbal carries
// m_S minus this, so the sail's total mass is m_S
inline constexpr double kYawBodyMass = 1e-9;

// radius of a tether's circular cross-section assumed for its (negligible) axial inertia [m]
inline constexpr double kTetherRadius = 0.005;

// Returns the MJCF text for parameters p. The balloon starts at altitude h0 [m] (a display default:
// qpos is the paper's z, so any altitude can be set at run time).
std::string BuildMjcf(const Params& p, double h0 = 35000.0);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_MJCF_BUILDER_H_
