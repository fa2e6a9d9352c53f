// MJCF of the stratospheric satellite, generated from the parameter file (one source of truth).
//
// Kinematic tree (MuJoCo world frame W: x east, y north, z up; see frames.h):
//   world
//   └─ balloon   slide balloon_x, balloon_y, balloon_z   (qpos = paper x, y, z; armature = m')
//      └─ tether hinge tether_alpha, tether_beta          (qpos = paper alpha, beta)
//         ├─ sail_mass (no joint: welded to the tether's lower end O_S; carries the sail's mass
//         │             m_S as a point at O_S)
//         └─ sail_gimbal (at O_S; light, J_z about every axis)
//            │    hinge sail_level_beta  (= beta)    } free hinges, no constraint: the sail is a
//            │    hinge sail_level_alpha (= alpha)   } body pinned at O_S that turns only under
//            │                                         the moments applied to it (below)
//            └─ sail (at O_S; light, J_z about every axis, the sail's shape)
//                 hinge sail_yaw                     (qpos = paper psi, about the world vertical)
// MuJoCo has nq = nv = 8; the paper's q = [x, y, z, alpha, beta, psi] is qpos[0, 1, 2, 3, 4, 7].
//
// Why this tree: a yaw hinge about the tether's own axis is not the paper's sail (it couples psi
// with alpha by -J_z sin(beta)). The sail body is where the sail is (MuJoCo's viewer and the video
// show balloon, tether and sail connected as the real system is), and it stays level without any
// constraint: the three hinges gimbal-level-yaw let the sail turn freely against the tether (no
// joint passes a moment on), its centre of mass is the pivot O_S (the sail's mass m_S sits there on
// the tether, so the pivot's reaction has no moment), and its inertia is J_z about every axis (no
// gyroscopic moment). By Euler's equations it then turns only about the moment applied to it, and
// force_callbacks applies only the vertical part of the sail's moment: started level, the sail
// stays level, with sail_level_beta = beta and sail_level_alpha = alpha up to rounding (measured
// 4.3e-20 rad over the 10000 s paper scenario). That is the paper's sail exactly: its kinetic
// energy is 1/2 m_S |r_S'|^2 + 1/2 J_z psi'^2 (the centre of mass moves with O_S while the sail
// is level), and the horizontal moments of its forces do no virtual work on q (their generalized
// forces are those of the forces at O_S, lagrange_model.cc (D5)). The earlier tree tied the level
// hinges to beta and alpha by joint equality constraints: the same results to rounding, and a
// constraint stage that cost a quarter of MuJoCo's step (README, "Performance").
// The masses on the sail side are split so that nothing heavy turns with the sail: MuJoCo expresses
// inertias about the tree's centre of mass 15 km away, and a heavy turning body loses J_z to
// cancellation (|dH_psi,psi| / J_z = 1.1e-8 at 0.5 rad tilt, measured with one body); on light
// bodies it stays at rounding level.
//
// Gravity is off in the model (per-body gravity g_B, g_T, g_S is applied by force_callbacks),
// contacts are off, and no geom carries mass: every inertia is an explicit <inertial>.
#ifndef STRATOSAT_MUJOCO_MJCF_BUILDER_H_
#define STRATOSAT_MUJOCO_MJCF_BUILDER_H_

#include <string>

#include "model/chain_spec.h"  // kTetherRadius
#include "model/params.h"

namespace stratosat {

// names shared by the builder and the code that checks a loaded model (engine_model.cc)
namespace mjcf_names {
inline constexpr const char* kBalloon = "balloon";
inline constexpr const char* kTether = "tether";
inline constexpr const char* kSailMass = "sail_mass";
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

// mass of each of the two turning sail bodies, sail_gimbal and sail [kg], at O_S: MuJoCo needs a
// positive mass on every moving body; sail_mass carries m_S minus twice this, so the sail's total
// mass is m_S
inline constexpr double kYawBodyMass = 1e-9;

// Returns the MJCF text for parameters p. The balloon starts at altitude h0 [m] (a display default:
// qpos is the paper's z, so any altitude can be set at run time).
std::string BuildMjcf(const Params& p, double h0 = 35000.0);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_MJCF_BUILDER_H_
