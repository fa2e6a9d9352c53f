// MJCF of the stratospheric satellite with a segmented (flexible) tether, generated with tinyxml2
// from the parameter file, for any number of segments N >= 1.
//
// Kinematic tree (MuJoCo world frame W: x east, y north, z up; see frames.h):
//   world
//   └─ balloon     slide balloon_x, balloon_y, balloon_z (qpos = paper x, y, z; armature = m')
//      │           (none when the balloon is fixed: ChainSpec::fixed_balloon)
//      └─ seg0     hinge seg0_alpha, seg0_beta [, slide seg0_stretch]  (node 0 = r_B)
//         └─ seg1  hinge seg1_alpha, seg1_beta [, slide seg1_stretch]  (node 1)
//            ...
//            └─ seg{N-1} ...
//               ├─ sail_mass   (no joint: the sail's mass m_S as a point at node N = O_S)
//               └─ sail_gimbal (at O_S; light: 1e-9 kg, 1e-9 kg m^2)
//                  │  hinge sail_level_beta, sail_level_alpha   free hinges, no constraint
//                  └─ sail (at O_S; light, J_z about every axis, the sail's shape)
//                       hinge sail_yaw (the sail's heading is the paper's psi)
//
// Segment i is a uniform rod of length L = l / N and mass m_T / N hanging from node i, with the
// inertia of a uniform rod about its centre (m L^2 / 12 across, m r^2 / 2 along). Its two hinges
// have the rigid model's axes (mjcf_builder.h: alpha about the paper's -y, then beta about the
// paper's -x), relative to the segment above: for N = 1 the tree, the masses, the inertias, the
// axes and the sail's bodies are the rigid model's (mjcf_builder.h), so the chain of one segment is
// the same mechanical system in the same coordinates.
// Stretch (ChainSpec::EA > 0): a slide joint along the segment's axis at its upper node, stiffness
// k = EA / L (a linear-elastic rod, Hooke's law F = EA strain) and damping c = 2 zeta sqrt(k m_seg)
// (zeta: the damping ratio of one segment's mass on its spring). Inextensible without EA.
//
// How the sail stays level (the paper's assumption): as in the rigid model (mjcf_builder.h), with no
// constraint. The sail hangs from the last segment on a free gimbal at its centre of mass O_S, its
// mass sits on the segment (sail_mass), its light yaw body has J_z about every axis, and the
// engine applies only the vertical part of the moment of its loads (chain_sim.h): by Euler's
// equations it turns only about the vertical, so started level it stays level whatever the chain
// does, to rounding (chain_sim_test). Its kinetic energy is then 1/2 m_S |O_S'|^2 + 1/2 J_z psi'^2,
// the paper's, for any N. The gimbal's angles are whatever undoes the last segment's tilt; they
// carry no energy (ChainSim::SetStraightState sets them level).
// Gravity is off in the model (chain_sim.h applies per-segment gravity), contacts off, every
// inertia explicit, as in mjcf_builder.h.
#ifndef STRATOSAT_MUJOCO_CHAIN_MJCF_H_
#define STRATOSAT_MUJOCO_CHAIN_MJCF_H_

#include <string>

#include "model/chain_spec.h"
#include "model/params.h"

namespace stratosat {

// names of the chain's parts
std::string ChainSegmentName(int i);                   // "seg{i}"
std::string ChainJointName(int i, const char* which);  // "seg{i}_{which}" (alpha, beta, stretch)

// Returns the MJCF text for parameters p and spec; the balloon starts at altitude h0 [m].
// Throws std::invalid_argument for segments outside [1, kMaxChainSegments] or EA, zeta, hinge
// damping negative or not finite (the scenario reader checks them first, with InputError).
std::string BuildChainMjcf(const Params& p, const ChainSpec& spec, double h0 = 35000.0);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_CHAIN_MJCF_H_
