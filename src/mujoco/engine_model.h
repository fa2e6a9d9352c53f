// The map between MuJoCo's coordinates and the paper's q = [x, y, z, alpha, beta, psi].
//
// The MJCF (mjcf_builder.h) has bodies balloon > tether > sail_gimbal > sail and nq = nv = 8:
// balloon_x, balloon_y, balloon_z, tether_alpha, tether_beta, sail_level_beta, sail_level_alpha,
// sail_yaw. The slide axes are the paper's unit vectors, so qpos of the balloon IS the paper's x,
// y, z (no sign flips here; frames.h did them when the MJCF was built). With the two level hinges
// tied to beta and alpha, the 8 MuJoCo velocities are v8 = G v6 with the constant 8x6 matrix G
// (rows: x, y, z, alpha, beta, beta, alpha, psi). Hence, in paper coordinates,
//   H = G^T M8 G,   n = G^T qfrc_bias,   Q = G^T qfrc_applied_total,
//   q'' = qacc[x, y, z, a, b, psi].
#ifndef STRATOSAT_MUJOCO_ENGINE_MODEL_H_
#define STRATOSAT_MUJOCO_ENGINE_MODEL_H_

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <string>

namespace stratosat {

// indices of the model's parts, resolved and checked once after loading
struct EngineIndex {
  int body_balloon = -1, body_tether = -1, body_sail_gimbal = -1, body_sail = -1;
  int qpos[8] = {};  // qpos address of the 8 joints, in the order of the header comment
  int dof[8] = {};   // dof address of the same joints
  int actuator_rudder = -1;
  // for each of the paper's 6 coordinates, the MuJoCo dof that carries it
  int paper_dof[6] = {};
};

// Checks that m has exactly the joints, bodies, actuator and userdata slot this code expects
// (names, types, axes, parent bodies, equality constraints); throws InputError naming `source` and
// the offending element otherwise.
EngineIndex ResolveModel(const mjModel* m, const std::string& source);

using Mat86 = Eigen::Matrix<double, 8, 6>;
// G: MuJoCo velocities from paper velocities, v8 = G v6 (in MuJoCo dof order)
Mat86 PaperToEngineMap(const EngineIndex& idx);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_ENGINE_MODEL_H_
