// Why a run stopped (src/sim/run_failure.h): for each kind of failure (a divergence with the last
// finite state, with the integrator's rejected state, with MuJoCo's warnings, a controller
// failure, a divergence known only by its time) exactly the summary.json keys that AddTo adds and
// their values, and the message naming the cause, the time and the last finite state and its time.
#include "sim/run_failure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace stratosat {
namespace {

State StateOf(double base) {
  State s;
  for (int i = 0; i < 6; ++i) {
    s.q[i] = base + i;
    s.qd[i] = -(base + i) / 10;
  }
  return s;
}

// a divergence at t = 12.3 s found after a step from the state at 12.2 s
RunFailure Diverged() {
  RunFailure f;
  f.status = "diverged";
  f.cause = "x is not finite";
  f.time = 12.3;
  f.last_finite_time = 12.2;
  f.last_finite_state = StateOf(1);
  f.has_last_sample = true;
  f.last_sample.t = 12.2;
  f.last_sample.s = f.last_finite_state;
  return f;
}

std::set<std::string> Keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

// what AddTo adds to a summary that holds other keys already (which it keeps)
nlohmann::json Added(const RunFailure& f) {
  nlohmann::json summary = {{"status", f.status}, {"steps", 122}};
  f.AddTo(summary);
  EXPECT_EQ(summary["status"], f.status);  // not AddTo's: the caller writes the status
  EXPECT_EQ(summary["steps"], 122);
  summary.erase("status");
  summary.erase("steps");
  return summary;
}

TEST(RunFailureTest, DivergenceWithLastFiniteState) {
  const nlohmann::json j = Added(Diverged());
  EXPECT_EQ(Keys(j),
            (std::set<std::string>{"failure_time_s", "last_finite_time_s", "last_finite_state"}));
  EXPECT_EQ(j["failure_time_s"], 12.3);
  EXPECT_EQ(j["last_finite_time_s"], 12.2);
  // the state in full precision, q and q' in the paper's coordinate order
  EXPECT_EQ(j["last_finite_state"]["q"], nlohmann::json({1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
  EXPECT_EQ(j["last_finite_state"]["qd"], nlohmann::json({-0.1, -0.2, -0.3, -0.4, -0.5, -0.6}));
}

TEST(RunFailureTest, DivergenceMessageNamesTimeCauseAndLastFiniteState) {
  EXPECT_EQ(Diverged().Message(),
            "diverged at t = 12.3 s: x is not finite; last finite state at t = 12.2 s: "
            "q = [1, 2, 3, 4, 5, 6], q' = [-0.1, -0.2, -0.3, -0.4, -0.5, -0.6] "
            "(x, y, z [m], alpha, beta, psi [rad]; rates per s)");
}

TEST(RunFailureTest, MessageHasTenSignificantDigits) {
  // t = 9999.9 s after 99999 steps of 0.1 s and the state at 35 km: 10 digits tell the failing
  // step from the one before and keep the state readable
  RunFailure f = Diverged();
  f.time = 9999.9;
  f.last_finite_time = 9999.8;
  f.last_finite_state.q[2] = -35000.123456789012;
  const std::string m = f.Message();
  EXPECT_NE(m.find("diverged at t = 9999.9 s: "), std::string::npos) << m;
  EXPECT_NE(m.find("last finite state at t = 9999.8 s: "), std::string::npos) << m;
  EXPECT_NE(m.find("q = [1, 2, -35000.12346, 4, 5, 6]"), std::string::npos) << m;
}

TEST(RunFailureTest, RejectedStateIsTheFailureState) {
  // the integrator's finite state that left the model's bounds, beside the last trusted one
  RunFailure f = Diverged();
  f.has_rejected_state = true;
  f.rejected_state = StateOf(100);
  const nlohmann::json j = Added(f);
  EXPECT_EQ(Keys(j), (std::set<std::string>{"failure_time_s", "last_finite_time_s",
                                            "last_finite_state", "failure_state"}));
  EXPECT_EQ(j["failure_state"]["q"], nlohmann::json({100.0, 101.0, 102.0, 103.0, 104.0, 105.0}));
  EXPECT_EQ(j["failure_state"]["qd"][5], -10.5);
  EXPECT_EQ(j["last_finite_state"]["q"][0], 1.0);  // not replaced by the rejected one
}

TEST(RunFailureTest, MujocoWarningsInWords) {
  RunFailure f = Diverged();
  MujocoWarning w;
  w.type = mjWARN_BADQACC;
  w.name = "mjWARN_BADQACC";
  w.meaning = "bad qacc";
  w.count = 2;
  w.lastinfo = 7;
  w.subject = "dof 7 (joint sail_yaw)";
  f.mujoco_warnings = {w};
  const nlohmann::json j = Added(f);
  ASSERT_TRUE(j.contains("mujoco_warnings"));
  ASSERT_EQ(j["mujoco_warnings"].size(), 1u);
  EXPECT_EQ(j["mujoco_warnings"][0], nlohmann::json({{"name", "mjWARN_BADQACC"},
                                                     {"meaning", "bad qacc"},
                                                     {"count", 2},
                                                     {"lastinfo", 7},
                                                     {"subject", "dof 7 (joint sail_yaw)"}}));
  // none raised: no key (not an empty array)
  EXPECT_FALSE(Added(Diverged()).contains("mujoco_warnings"));
}

TEST(RunFailureTest, ControllerFailure) {
  RunFailure f;
  f.status = "controller_failed";
  f.cause = "controller level 2 (tether control): A_S^d is not finite at t = 40 s";
  f.time = 40.0;
  f.last_finite_time = 40.0;
  f.last_finite_state = StateOf(0);
  f.controller_level = 2;
  f.controller_quantity = "A_S^d";
  const nlohmann::json j = Added(f);
  EXPECT_EQ(Keys(j), (std::set<std::string>{"failure_time_s", "last_finite_time_s",
                                            "last_finite_state", "controller_failure"}));
  EXPECT_EQ(j["controller_failure"],
            nlohmann::json({{"level", 2}, {"quantity", "A_S^d"}, {"cause", f.cause}}));
  // the cause alone says what failed (no "diverged at"), then the state it failed at
  const std::string m = f.Message();
  EXPECT_EQ(m.rfind(f.cause + "; last finite state at t = 40 s: q = [0, 1, 2, 3, 4, 5]", 0), 0u)
      << m;
  EXPECT_EQ(m.find("diverged"), std::string::npos) << m;
}

TEST(RunFailureTest, NonFiniteTimesAreNullAndNoStateIsClaimed) {
  // no finite state known: no last_finite_state key and no state in the message; JSON has no NaN
  // or infinity, so the times are null
  RunFailure f;
  f.cause = "energy is infinite";
  f.time = INFINITY;
  const nlohmann::json j = Added(f);
  EXPECT_EQ(Keys(j), (std::set<std::string>{"failure_time_s", "last_finite_time_s"}));
  EXPECT_TRUE(j["failure_time_s"].is_null());
  EXPECT_TRUE(j["last_finite_time_s"].is_null());
  EXPECT_EQ(f.Message(), "diverged at t = inf s: energy is infinite");
  f.time = NAN;
  EXPECT_TRUE(Added(f)["failure_time_s"].is_null());
}

TEST(RunFailureTest, DivergenceErrorKnownByTimeAndCause) {
  const DivergenceError e(5.5, "beta left [-pi/2, pi/2]");
  EXPECT_STREQ(e.what(), "diverged at t = 5.5 s: beta left [-pi/2, pi/2]");
  EXPECT_EQ(e.time, 5.5);
  EXPECT_EQ(e.failure.status, "diverged");
  EXPECT_EQ(e.failure.time, 5.5);
  EXPECT_FALSE(e.failure.has_last_sample);
  EXPECT_TRUE(std::isnan(e.failure.last_finite_time));
  nlohmann::json j;
  e.failure.AddTo(j);
  EXPECT_EQ(Keys(j), (std::set<std::string>{"failure_time_s", "last_finite_time_s"}));
  EXPECT_EQ(j["failure_time_s"], 5.5);
}

TEST(RunFailureTest, ExceptionsCarryTheFailure) {
  const RunFailure f = Diverged();
  const DivergenceError d(f);
  EXPECT_EQ(d.time, 12.3);
  EXPECT_EQ(d.failure.last_finite_state.q, f.last_finite_state.q);
  EXPECT_EQ(d.what(), f.Message());
  // one catch clause for both kinds (run_scenario.cc), and a std::runtime_error for the rest
  try {
    throw DivergenceError(f);
  } catch (const SimulationFailure& e) {
    EXPECT_EQ(e.failure.status, "diverged");
    EXPECT_EQ(std::string(e.what()), f.Message());
  }
  const SimulationFailure s(f);
  const std::runtime_error& base = s;
  EXPECT_EQ(std::string(base.what()), f.Message());
}

}  // namespace
}  // namespace stratosat
