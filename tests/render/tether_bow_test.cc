// The bow of a segmented tether from its chord (render/tether_bow.h): offsets of known shapes, the
// exaggeration keeping the ends, and inputs it cannot measure.
#include "render/tether_bow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace stratosat {
namespace {

// every tolerance below: coordinates of 35 km in double carry ~1e-11 m of rounding; 1e-9 m is
// a hundred times that and far below any offset the tests build (metres)
constexpr double kTol = 1e-9;

TEST(TetherBow, StraightTiltedTetherHasNoBow) {
  // 15 km from 35 km down to 20 km, tilted east and south, 5 nodes on the line
  std::vector<Vec3> r;
  for (int i = 0; i <= 4; ++i)
    r.push_back({300.0 * i / 4, 200.0 * i / 4, -35000 + 15000.0 * i / 4});
  const TetherBow b = ComputeTetherBow(r);
  ASSERT_TRUE(b.valid());
  ASSERT_EQ(b.east.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(b.east[i], 0, kTol);
    EXPECT_NEAR(b.north[i], 0, kTol);
    EXPECT_NEAR(b.altitude[i], 35000 - 15000.0 * i / 4, kTol);
  }
  EXPECT_NEAR(b.max_offset, 0, kTol);
  EXPECT_NEAR(b.shortening, 0, kTol);
}

TEST(TetherBow, OffsetsAreHorizontalFromTheChordAtTheNodesAltitude) {
  // chord from (0, 0, -35000) to (750, 0, -20000) (paper frame); the middle node at 27.5 km is
  // 30 m east and 40 m SOUTH (paper +y) of the chord point there, (375, 0, -27500)
  const std::vector<Vec3> r = {{0, 0, -35000}, {405, 40, -27500}, {750, 0, -20000}};
  const TetherBow b = ComputeTetherBow(r);
  ASSERT_TRUE(b.valid());
  EXPECT_NEAR(b.east[1], 30, kTol);
  EXPECT_NEAR(b.north[1], -40, kTol);  // south is negative north
  EXPECT_NEAR(b.altitude[1], 27500, kTol);
  EXPECT_EQ(b.east[0], 0);
  EXPECT_EQ(b.north[2], 0);
  EXPECT_NEAR(b.max_offset, 50, kTol);
  EXPECT_EQ(b.max_node, 1);
  const double along = std::hypot(405, 40, 7500) + std::hypot(750 - 405, -40, 7500);
  EXPECT_NEAR(b.shortening, along - std::hypot(750, 0, 15000), kTol);
  EXPECT_GT(b.shortening, 0.1);  // the test shape is not straight to rounding

  // drawn with the bow 10x: the middle node 300 m east and 400 m south of the chord point, the
  // ends exactly where they are
  const std::vector<Vec3> e = ExaggerateBow(r, 10);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0], r[0]);
  EXPECT_EQ(e[2], r[2]);
  EXPECT_NEAR(e[1][0], 375 + 300, kTol);
  EXPECT_NEAR(e[1][1], 400, kTol);
  EXPECT_NEAR(e[1][2], -27500, kTol);
  // gain 1 is the tether itself
  const std::vector<Vec3> same = ExaggerateBow(r, 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(same[1][k], r[1][k], kTol);
}

TEST(TetherBow, EndsAtOneAltitudeUseTheNodesShareOfTheChain) {
  // a tether lying flat (never in flight): the chord point of node i is at i / N along the chord
  const std::vector<Vec3> r = {{0, 0, -100}, {50, 10, -100}, {100, 0, -100}};
  const TetherBow b = ComputeTetherBow(r);
  ASSERT_TRUE(b.valid());
  EXPECT_NEAR(b.east[1], 0, kTol);
  EXPECT_NEAR(b.north[1], -10, kTol);
  EXPECT_NEAR(b.max_offset, 10, kTol);
}

TEST(TetherBow, WhatCannotBeMeasuredIsNotValid) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<Vec3>> bad = {
      {},
      {{0, 0, -35000}},
      {{0, 0, -35000}, {nan, 0, -27500}, {0, 0, -20000}},
      {{0, 0, -35000}, {0, inf, -27500}, {0, 0, -20000}},
      {{0, 0, -35000}, {0, 0, -27500}, {0, 0, -inf}},
  };
  for (const std::vector<Vec3>& r : bad) {
    EXPECT_FALSE(ComputeTetherBow(r).valid()) << r.size() << " nodes";
    EXPECT_EQ(ExaggerateBow(r, 10).size(), r.size());  // returned as given
  }
  // two nodes: the rigid rod, valid and straight
  const TetherBow rod = ComputeTetherBow({{0, 0, -35000}, {100, 0, -20000}});
  EXPECT_TRUE(rod.valid());
  EXPECT_EQ(rod.max_offset, 0);
}

}  // namespace
}  // namespace stratosat
