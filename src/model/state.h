// State of the stratospheric satellite in the paper's generalized coordinates.
//
// q = [x, y, z, alpha, beta, psi] (paper frame: x east, y south, z down; O_e on the ground):
// x, y, z: balloon tether point r_B [m]; alpha, beta: tether angles [rad], tether unit vector
// e = (-sin(alpha) cos(beta), sin(beta), cos(alpha) cos(beta)); psi: sail yaw about the vertical
// [rad], positive from east toward south.
#ifndef STRATOSAT_MODEL_STATE_H_
#define STRATOSAT_MODEL_STATE_H_

#include <Eigen/Dense>

namespace stratosat {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// indices into q
enum Coord { kX = 0, kY = 1, kZ = 2, kAlpha = 3, kBeta = 4, kPsi = 5 };

struct State {
  Vec6 q = Vec6::Zero();   // generalized coordinates [m, m, m, rad, rad, rad]
  Vec6 qd = Vec6::Zero();  // their time derivatives [m/s, m/s, m/s, rad/s, rad/s, rad/s]
};

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_STATE_H_
