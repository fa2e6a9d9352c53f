// The paper's closed-loop orbit change on a segmented tether through ScenarioRun on both of its
// engines, MuJoCo's chain (mujoco/chain_sim.h) and the analytic one (analytic/analytic_chain.h):
// the controller, observation and loads of a real run, engine against analytic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/scenario.h"
#include "sim/scenario_run.h"
#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

TEST(SegmentedEngines, ClosedLoopRunsAgree) {
  // the paper scenario (dt 0.1 s) with 8 segments, cut to 600 s: the maneuver's first part
  const std::string text = PaperScenarioText("duration = 10000.0", "duration = 600.0") +
                           "\n[tether]\nmodel = \"segments\"\nsegments = 8\n";
  ASSERT_NE(text.find("duration = 600.0"), std::string::npos);
  const Scenario sc = ParseScenario(text, "segmented.toml", ".");
  ScenarioRun mujoco(sc, "mujoco"), analytic(sc, "analytic");
  ASSERT_NE(mujoco.chain(), nullptr);
  ASSERT_NE(analytic.analytic_chain(), nullptr);
  double dy = 0, ddelta = 0, dT = 0, y_range = 0;
  while (!mujoco.done()) {
    const Sample a = mujoco.Step(), b = analytic.Step();
    dy = std::max(dy, std::fabs(a.s.q[kY] - b.s.q[kY]));
    ddelta = std::max(ddelta, std::fabs(a.delta - b.delta));
    dT = std::max(dT, std::fabs(a.top_tension_N - b.top_tension_N));
    y_range = std::max(y_range, std::fabs(a.s.q[kY] - sc.initial.q[kY]));
  }
  std::printf("600 s, N = 8: max |dy| %.3g m (y moved %.3g m), |ddelta| %.3g rad, |dT| %.3g N\n",
              dy, y_range, ddelta, dT);
  // the two engines step the same equations by the same RK4; the controller amplifies their
  // rounding (2e-10 m over 2000 s open loop, analytic_chain_test) but not to a visible figure
  EXPECT_LT(dy, 1e-6);
  EXPECT_LT(ddelta, 1e-8);
  EXPECT_LT(dT, 1e-6);
  EXPECT_GT(y_range, 0.1);  // the maneuver did start (measured: 0.149 m by 600 s)
}

}  // namespace
}  // namespace stratosat
