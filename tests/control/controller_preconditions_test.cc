// The parameter values that leave the controller's laws undefined or degenerate, one class at a
// time: each is found and named, the threshold's edge is accepted, and where the value makes the
// controller divide by zero the controller itself would fail (the check is not a guess).
#include "control/controller_preconditions.h"

#include <gtest/gtest.h>

#include <string>

#include "control/controller_error.h"
#include "control/hierarchical_controller.h"
#include "support/controller_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

constexpr double kDt = 0.1;  // the paper scenario's step [s]

State PaperInitial() {
  State s;
  s.q << 0, 1000, -35000, 0, 0, 0;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

std::vector<ControllerProblem> Problems(const Params& p, const ControllerConfig& c = {},
                                        const Trajectory& t = {}, const State& s = PaperInitial()) {
  return ControllerProblems(p, c, t, kDt, s);
}

// the single problem expected, by key
void ExpectOnly(const std::vector<ControllerProblem>& problems, const std::string& key,
                ControllerProblem::Source source, const std::string& in_problem) {
  ASSERT_EQ(problems.size(), 1u) << (problems.empty() ? "none" : problems[0].key);
  EXPECT_EQ(problems[0].key, key);
  EXPECT_EQ(problems[0].source, source);
  EXPECT_NE(problems[0].problem.find(in_problem), std::string::npos) << problems[0].problem;
  EXPECT_FALSE(problems[0].accepted.empty());
  std::cout << key << ": " << problems[0].problem << " (accepted: " << problems[0].accepted
            << ")\n";
}

TEST(ControllerPreconditionsTest, PaperDesignIsWellDefined) {
  EXPECT_TRUE(Problems(PaperParams()).empty());
  ControllerConfig rr;
  rr.sail_force_model = ControllerConfig::SailForceModel::kRudderReaction;
  EXPECT_TRUE(Problems(PaperParams(), rr).empty());
}

struct ZeroCase {
  const char* key;
  double Params::*field;
};

class ZeroAuthority : public ::testing::TestWithParam<ZeroCase> {};

TEST_P(ZeroAuthority, IsNamedAndWouldMakeTheControllerFail) {
  const ZeroCase& z = GetParam();
  Params p = PaperParams();
  p.*(z.field) = 0.0;
  ExpectOnly(Problems(p), z.key, ControllerProblem::Source::kParams, "is 0");
  // the oracle: the controller, run anyway, divides by zero at the paper's initial state
  HierarchicalController c(p, ControllerConfig{}, Trajectory{});
  EXPECT_THROW(c.Update(0.0, PaperInitial()), ControllerError);
}

INSTANTIATE_TEST_SUITE_P(Table, ZeroAuthority,
                         ::testing::Values(ZeroCase{"sail.rho_S", &Params::rho_S},
                                           ZeroCase{"sail.S_S", &Params::S_S},
                                           ZeroCase{"sail.C_SC", &Params::C_SC},
                                           ZeroCase{"rudder.S_R", &Params::S_R},
                                           ZeroCase{"rudder.C_RC", &Params::C_RC},
                                           ZeroCase{"rudder.x_OR", &Params::x_OR}),
                         [](const ::testing::TestParamInfo<ZeroCase>& i) {
                           std::string n = i.param.key;
                           n[n.find('.')] = '_';
                           return n;
                         });

TEST(ControllerPreconditionsTest, NoWindShearAtTheSail) {
  Params p = PaperParams();
  p.V20 = p.V35;  // the sail drifts with its own air
  State s = PaperInitial();
  s.qd[kX] = p.V35;
  // the steady drift is reported; at the initial state the sail has no airspeed either
  const std::vector<ControllerProblem> pr = Problems(p, {}, {}, s);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[0].key, "wind.V20");
  EXPECT_NE(pr[0].problem.find("|V35 - V20| = |30 - 30| = 0 m/s"), std::string::npos)
      << pr[0].problem;
  EXPECT_EQ(pr[1].key, "initial.xd");
  HierarchicalController c(p, ControllerConfig{}, Trajectory{});
  EXPECT_THROW(c.Update(0.0, s), ControllerError);
}

TEST(ControllerPreconditionsTest, RelativeWindThresholdIsOneMeterPerSecond) {
  Params p = PaperParams();
  p.V20 = p.V35 - 0.999;  // just below 1 m/s (the difference 0.999 is exact to 1e-15 m/s)
  // the drift is reported first; the paper's initial state drifts with V35, so its sail airspeed
  // is the same 0.999 m/s
  const std::vector<ControllerProblem> pr = Problems(p);
  ASSERT_EQ(pr.size(), 2u);
  EXPECT_EQ(pr[0].key, "wind.V20");
  EXPECT_NE(pr[0].problem.find("= 0.999 m/s, is below 1 m/s"), std::string::npos) << pr[0].problem;
  EXPECT_EQ(pr[1].key, "initial.xd");
  p.V20 = p.V35 - 1.0;  // at the threshold: accepted
  EXPECT_TRUE(Problems(p).empty());
  p.V20 = p.V35 + 1.0;  // the sign does not matter
  EXPECT_TRUE(Problems(p).empty());
}

TEST(ControllerPreconditionsTest, WithoutBalloonDragV35ActsOnNothing) {
  // no balloon drag: the balloon does not drift with V35, so V35 = V20 is no degeneracy; only the
  // sail's airspeed at the initial state counts (25 m/s here)
  Params p = PaperParams();
  p.rho_B = 0.0;
  p.V20 = p.V35;
  State s = PaperInitial();
  s.qd[kX] = p.V20 + 25.0;
  EXPECT_TRUE(Problems(p, {}, {}, s).empty());
}

TEST(ControllerPreconditionsTest, InitialAirspeedAtTheSail) {
  const Params p = PaperParams();
  State s = PaperInitial();
  s.qd[kX] = p.V20;  // the sail point moves with the 20 km wind
  ExpectOnly(Problems(p, {}, {}, s), "initial.xd", ControllerProblem::Source::kScenario,
             "V_S = 0 m/s");
  s.qd[kX] = p.V20 + 0.5;
  ExpectOnly(Problems(p, {}, {}, s), "initial.xd", ControllerProblem::Source::kScenario,
             "V_S = 0.5 m/s");
  s.qd[kX] = p.V20 + 1.0;
  EXPECT_TRUE(Problems(p, {}, {}, s).empty());
}

TEST(ControllerPreconditionsTest, SailAndRudderCentresTogether) {
  // x_OA = x_OR: in yaw equilibrium the rudder cancels the sail's force, for both design models
  for (auto model : {ControllerConfig::SailForceModel::kPaper,
                     ControllerConfig::SailForceModel::kRudderReaction}) {
    ControllerConfig c;
    c.sail_force_model = model;
    Params p = PaperParams();
    p.x_OA = p.x_OR;
    ExpectOnly(Problems(p, c), "rudder.x_OR", ControllerProblem::Source::kParams,
               "net lateral force");
    // share 1 - x_OA / x_OR = 0.005: below the 1% threshold; 0.02: accepted
    p.x_OA = 0.995 * p.x_OR;
    EXPECT_EQ(Problems(p, c).size(), 1u);
    p.x_OA = 0.98 * p.x_OR;
    EXPECT_TRUE(Problems(p, c).empty());
    // the sail's centre twice as far back as the rudder's: share -1, well defined
    p.x_OA = 2.0 * p.x_OR;
    EXPECT_TRUE(Problems(p, c).empty());
  }
}

TEST(ControllerPreconditionsTest, ManeuverShorterThanHundredControlPeriods) {
  Trajectory t;
  t.t_s = 0.05;  // below one step
  ExpectOnly(Problems(PaperParams(), {}, t), "trajectory.t_s", ControllerProblem::Source::kScenario,
             "100 control periods");
  t.t_s = 9.99;  // below 100 dt = 10 s
  EXPECT_EQ(Problems(PaperParams(), {}, t).size(), 1u);
  t.t_s = 10.0;  // 100 dt: accepted (0.1 * 100 = 10 exactly in double)
  EXPECT_TRUE(Problems(PaperParams(), {}, t).empty());
  // with a step of 1 ms the control period resolves t_s = 0.5 s, the feed-forward's central
  // differences (h = 0.01 s) do not; without feed-forward there are none
  t.t_s = 0.5;
  EXPECT_TRUE(ControllerProblems(PaperParams(), {}, t, 1e-3, PaperInitial()).size() == 1u);
  EXPECT_NE(ControllerProblems(PaperParams(), {}, t, 1e-3, PaperInitial())[0].problem.find(
                "central differences"),
            std::string::npos);
  ControllerConfig no_ff;
  no_ff.feedforward = ControllerConfig::Feedforward::kNone;
  EXPECT_TRUE(ControllerProblems(PaperParams(), no_ff, t, 1e-3, PaperInitial()).empty());
  t.t_s = 1.0;  // 100 h
  EXPECT_TRUE(ControllerProblems(PaperParams(), {}, t, 1e-3, PaperInitial()).empty());
  // a constant trajectory has no t_s
  t.kind = Trajectory::Kind::kConstant;
  t.t_s = 1e-6;
  EXPECT_TRUE(Problems(PaperParams(), {}, t).empty());
}

TEST(ControllerPreconditionsTest, EveryProblemIsListed) {
  // several at once, in the order of the checks (sail, rudder, share, wind, initial, trajectory)
  Params p = PaperParams();
  p.rho_S = 0;
  p.C_RC = 0;
  Trajectory t;
  t.t_s = 1.0;
  const std::vector<ControllerProblem> pr = Problems(p, {}, t);
  ASSERT_EQ(pr.size(), 3u);
  EXPECT_EQ(pr[0].key, "sail.rho_S");
  EXPECT_EQ(pr[1].key, "rudder.C_RC");
  EXPECT_EQ(pr[2].key, "trajectory.t_s");
}

}  // namespace
}  // namespace stratosat
