// y_d(t) of eq. (21) and its derivatives.
#include "control/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stratosat {
namespace {

TEST(TrajectoryTest, PaperEquation21) {
  Trajectory t;  // P_A = 1000, P_B = 0, t_s = 1e4: y_d = -500 tanh(1e-3 t - 5) + 500
  // hand values: tanh(5) = 0.99990920426, so y_d(0) = 500 (1 + tanh 5) = 999.95460213 m and
  // y_d(10000) = 500 (1 - tanh 5) = 0.04539787 m; tanh(0) = 0 gives y_d(5000) = 500 m exactly
  // (1e-7 m: the 11 digits of the hand values; the double evaluation is ~1e-13 m off)
  EXPECT_NEAR(t.Eval(0)[0], 999.95460213, 1e-7);
  EXPECT_NEAR(t.Eval(10000)[0], 0.04539787, 1e-7);
  EXPECT_NEAR(t.Eval(5000)[0], 500.0, 1e-12);
  // symmetry of tanh: the maneuver is point-symmetric about its middle,
  // y_d(5000 + s) + y_d(5000 - s) = 1000 m, with y_d' even and y_d'' odd about it. The arguments
  // 1e-3 t - 5 of the pair are each rounded (~1e-15), which moves y_d by up to
  // 500 m * 2e-15 = 1e-12 m, y_d' by 0.5 m/s * 2e-15 and y_d'' by 1e-3 m/s^2 * 2e-15: bounds 3x that
  for (double s : {1.0, 765.5, 3000.0, 5000.0}) {
    const auto a = t.Eval(5000 + s), b = t.Eval(5000 - s);
    EXPECT_NEAR(a[0] + b[0], 1000.0, 3e-12) << s;
    EXPECT_NEAR(a[1], b[1], 3e-15) << s;
    EXPECT_NEAR(a[2], -b[2], 6e-18) << s;
  }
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
