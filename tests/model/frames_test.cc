// The paper frame P (x east, y south, z down) against MuJoCo's world W (x east, y north, z up),
// src/model/frames.h: the hand values of the unit vectors, PaperToWorld and WorldToPaper inverse
// to each other, R_WP a proper rotation (orthonormal, det +1, handedness kept) and exactly the
// rotation by pi about the east axis (Rodrigues' formula).
//
// The conversions only flip signs, which is exact in floating point: every comparison of this file
// is exact except the one with Rodrigues' formula, which evaluates sin(pi) and cos(pi) in double.
#include "model/frames.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace stratosat {
namespace {

using Mat3 = std::array<Vec3, 3>;  // rows

const Vec3 kEx = {1, 0, 0}, kEy = {0, 1, 0}, kEz = {0, 0, 1};

// R_WP as a matrix: column j is the image of the paper frame's unit vector j
Mat3 PaperToWorldMatrix() {
  const Vec3 c[3] = {PaperToWorld(kEx), PaperToWorld(kEy), PaperToWorld(kEz)};
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = c[j][i];
  return r;
}

Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double Det(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Vec3 RandomVec(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-4e4, 4e4);  // positions of the run, up to 40 km
  return {u(rng), u(rng), u(rng)};
}

TEST(FramesTest, UnitVectorsByHand) {
  // east stays east; south is minus north; down is minus up
  EXPECT_EQ(PaperToWorld(kEx), (Vec3{1, 0, 0}));
  EXPECT_EQ(PaperToWorld(kEy), (Vec3{0, -1, 0}));
  EXPECT_EQ(PaperToWorld(kEz), (Vec3{0, 0, -1}));
  // and back: north is minus south, up is minus down
  EXPECT_EQ(WorldToPaper(kEx), (Vec3{1, 0, 0}));
  EXPECT_EQ(WorldToPaper(kEy), (Vec3{0, -1, 0}));
  EXPECT_EQ(WorldToPaper(kEz), (Vec3{0, 0, -1}));
  EXPECT_EQ(kPaperToWorldSign, (std::array<double, 3>{1.0, -1.0, -1.0}));
}

TEST(FramesTest, BalloonAt35KmIsAtWorldAltitude35Km) {
  // the paper's z(0) = 35000 m altitude is z_P = -35000 m (z down), world z = +35000 m (z up)
  const Vec3 r_P = {0, 1000, -35000};
  EXPECT_EQ(PaperToWorld(r_P), (Vec3{0, -1000, 35000}));
  EXPECT_EQ(AltitudeFromPaperZ(r_P[2]), 35000.0);
  EXPECT_EQ(AltitudeFromPaperZ(r_P[2]), PaperToWorld(r_P)[2]);  // the altitude is world z
  EXPECT_EQ(AltitudeFromPaperZ(0.0), 0.0);                      // O_e is on the ground
}

TEST(FramesTest, ConversionsAreInverse) {
  std::mt19937 rng(1);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 v = RandomVec(rng);
    ASSERT_EQ(WorldToPaper(PaperToWorld(v)), v);
    ASSERT_EQ(PaperToWorld(WorldToPaper(v)), v);
    // R_WP = R_PW (a rotation by pi is its own inverse)
    ASSERT_EQ(PaperToWorld(v), WorldToPaper(v));
  }
}

TEST(FramesTest, ProperRotation) {
  const Mat3 r = PaperToWorldMatrix();
  // R^T R = I: the columns are orthonormal
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double dot = 0;
      for (int k = 0; k < 3; ++k) dot += r[k][i] * r[k][j];
      EXPECT_EQ(dot, i == j ? 1.0 : 0.0) << i << "," << j;
    }
  // det +1: no reflection (det -1 would be a mirror, e.g. flipping z alone)
  EXPECT_EQ(Det(r), 1.0);
}

TEST(FramesTest, HandednessIsKept) {
  // both frames are right-handed: east x south = down in P, and R (a x b) = R a x R b for all a, b
  EXPECT_EQ(Cross(PaperToWorld(kEx), PaperToWorld(kEy)), PaperToWorld(kEz));
  std::mt19937 rng(2);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 a = RandomVec(rng), b = RandomVec(rng);
    // exact: each product of the cross product changes sign twice or not at all
    ASSERT_EQ(PaperToWorld(Cross(a, b)), Cross(PaperToWorld(a), PaperToWorld(b)));
  }
}

TEST(FramesTest, RotationByPiAboutEast) {
  // Rodrigues: R = cos(t) I + (1 - cos(t)) e e^T + sin(t) [e]x with e = east, t = pi
  const double t = M_PI;
  const Vec3 e = kEx;
  const double K[3][3] = {{0, -e[2], e[1]}, {e[2], 0, -e[0]}, {-e[1], e[0], 0}};
  const Mat3 r = PaperToWorldMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double rod =
          std::cos(t) * (i == j) + (1 - std::cos(t)) * e[i] * e[j] + std::sin(t) * K[i][j];
      // sin(M_PI) = 1.22e-16 in double (M_PI is pi rounded), so the off-diagonal (y, z) entries of
      // the formula are +-1.22e-16 instead of 0: 2e-16 leaves room for that alone, while any other
      // rotation (a wrong axis or angle, a reflection) is off by O(1)
      EXPECT_NEAR(r[i][j], rod, 2e-16) << i << "," << j;
    }
  // the axis is fixed, the other two are reversed
  EXPECT_EQ(PaperToWorld(e), e);
}

TEST(FramesTest, RawArrayOverloadsMatchAndMayAlias) {
  std::mt19937 rng(3);
  for (int k = 0; k < 100; ++k) {
    const Vec3 v = RandomVec(rng);
    Vec3 w{}, p{};
    PaperToWorld(v.data(), w.data());
    WorldToPaper(v.data(), p.data());
    ASSERT_EQ(w, PaperToWorld(v));
    ASSERT_EQ(p, WorldToPaper(v));
    // in place (out aliases in), as with MuJoCo's mjtNum[3]
    Vec3 a = v;
    PaperToWorld(a.data(), a.data());
    ASSERT_EQ(a, PaperToWorld(v));
    WorldToPaper(a.data(), a.data());
    ASSERT_EQ(a, v);
  }
}

}  // namespace
}  // namespace stratosat
