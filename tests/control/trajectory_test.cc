// y_d(t) of eq. (21) and its derivatives.
#include "control/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stratosat {
namespace {

TEST(TrajectoryTest, PaperEquation21) {
  Trajectory t;  // P_A = 1000, P_B = 0, t_s = 1e4: y_d = -500 tanh(1e-3 t - 5) + 500
  for (double time : {0.0, 1234.5, 5000.0, 9999.0}) {
    // same formula evaluated two ways: a few ulps of 1000 m
    EXPECT_NEAR(t.Eval(time)[0], -500 * std::tanh(1e-3 * time - 5) + 500, 1e-12);
  }
  EXPECT_NEAR(t.Eval(5000)[0], 500.0, 1e-12);
  EXPECT_GT(t.Eval(0)[0], 999.9);  // starts 1 km south (tanh(-5) = -0.99991)
  EXPECT_LT(t.Eval(10000)[0], 0.05);
}

TEST(TrajectoryTest, DerivativesMatchCentralDifferences) {
  Trajectory t;
  // [s]: y_d varies on 1 / k = 1000 s, so O(h^2) truncation is ~1e-6 relative
  const double h = 1.0;
  for (double time : {1000.0, 4000.0, 5000.0, 6500.0}) {
    const auto m = t.Eval(time - h), c = t.Eval(time), p = t.Eval(time + h);
    for (int k = 0; k < 4; ++k) {
      const double fd = (p[k] - m[k]) / (2 * h);
      // truncation (h k)^2 / 6 of the next derivative's scale, plus rounding eps |y| / h
      const double tol = 1e-5 * std::fabs(c[k + 1]) + 1e-12 * std::fabs(c[k]) / h + 1e-18;
      EXPECT_NEAR(c[k + 1], fd, tol) << "derivative " << k + 1 << " at t = " << time;
    }
  }
}

TEST(TrajectoryTest, Constant) {
  Trajectory t;
  t.kind = Trajectory::Kind::kConstant;
  t.P_A = 42;
  const auto v = t.Eval(77);
  EXPECT_EQ(v[0], 42);
  for (int k = 1; k < 5; ++k) EXPECT_EQ(v[k], 0);
}

}  // namespace
}  // namespace stratosat
