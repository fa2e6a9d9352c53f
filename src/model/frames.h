// The one place where the paper's frame meets MuJoCo's.
//
// Paper frame P (Xu & Huo 2014, Fig. 1): origin O_e on the ground, x east, y SOUTH, z DOWN.
// MuJoCo world W (this project's MJCF):   origin O_e on the ground, x east, y NORTH, z UP.
// W is P rotated by pi about the east axis: v_W = R_WP v_P with R_WP = diag(1, -1, -1) (det +1, a
// proper rotation, R_WP = R_PW). Every conversion between the two goes through the functions below;
// no other file flips a sign of y or z.
//
// The paper prints the initial state as z(0) = 35000 m. With z down and O_e on the ground that is
// an altitude, so this project's z_P of the balloon at 35 km is -35000 m (altitude h = -z_P = z_W).
#ifndef STRATOSAT_MODEL_FRAMES_H_
#define STRATOSAT_MODEL_FRAMES_H_

#include <array>

namespace stratosat {

using Vec3 = std::array<double, 3>;

// components of R_WP = diag(1, -1, -1); R_PW is the same matrix
inline constexpr std::array<double, 3> kPaperToWorldSign = {1.0, -1.0, -1.0};

// vector (or point, since the origins coincide) from paper frame to MuJoCo world frame
inline Vec3 PaperToWorld(const Vec3& v_P) {
  return {kPaperToWorldSign[0] * v_P[0], kPaperToWorldSign[1] * v_P[1],
          kPaperToWorldSign[2] * v_P[2]};
}

// vector (or point) from MuJoCo world frame to paper frame
inline Vec3 WorldToPaper(const Vec3& v_W) {
  return {kPaperToWorldSign[0] * v_W[0], kPaperToWorldSign[1] * v_W[1],
          kPaperToWorldSign[2] * v_W[2]};
}

// same for raw arrays (MuJoCo's mjtNum[3]); out may alias in
inline void PaperToWorld(const double* v_P, double* v_W) {
  for (int i = 0; i < 3; ++i) v_W[i] = kPaperToWorldSign[i] * v_P[i];
}
inline void WorldToPaper(const double* v_W, double* v_P) {
  for (int i = 0; i < 3; ++i) v_P[i] = kPaperToWorldSign[i] * v_W[i];
}

// altitude above the ground [m] of a paper-frame z coordinate
inline double AltitudeFromPaperZ(double z_P) { return -z_P; }

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_FRAMES_H_
