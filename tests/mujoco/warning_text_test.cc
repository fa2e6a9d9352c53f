// MuJoCo's warnings in words (src/mujoco/warning_text.cc): every mjtWarning of 2.2.2 has its name
// and meaning, and the index MuJoCo records is turned into the dof's joint or the actuator's name
// of the generated model.
#include "mujoco/warning_text.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mujoco/engine_sim.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(WarningTextTest, EveryWarningHasItsNameAndAMeaning) {
  const char* names[mjNWARNING] = {"mjWARN_INERTIA",   "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL",
                                   "mjWARN_VGEOMFULL", "mjWARN_BADQPOS",     "mjWARN_BADQVEL",
                                   "mjWARN_BADQACC",   "mjWARN_BADCTRL"};
  std::set<std::string> meanings;
  for (int w = 0; w < mjNWARNING; ++w) {
    EXPECT_EQ(WarningName(w), names[w]);
    meanings.insert(WarningMeaning(w));
  }
  EXPECT_EQ(meanings.size(), static_cast<size_t>(mjNWARNING));  // each its own words
  EXPECT_EQ(WarningName(mjNWARNING), "mjtWarning 8");
  EXPECT_EQ(WarningName(-1), "mjtWarning -1");
}

TEST(WarningTextTest, BadNumbersSayMuJoCoResetTheState) {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    EXPECT_TRUE(Has(WarningMeaning(w), "NaN, infinite or larger than 1e10")) << WarningMeaning(w);
    EXPECT_TRUE(Has(WarningMeaning(w), "reset")) << WarningMeaning(w);
  }
  EXPECT_TRUE(Has(WarningMeaning(mjWARN_BADQACC), "bad qacc: the accelerations were"));
  EXPECT_TRUE(Has(WarningMeaning(mjWARN_BADCTRL), "zero"));
}

class WarningSubjectTest : public ::testing::Test {
 protected:
  WarningSubjectTest() : sim_(PaperParams(), 0.1) {}
  EngineSim sim_;
};

TEST_F(WarningSubjectTest, DofAndQposNameTheirJoint) {
  const mjModel* m = sim_.model();
  // the generated model's dofs: balloon_x, _y, _z, tether_alpha, _beta, sail_level_beta, _alpha,
  // sail_yaw (mjcf_builder.h)
  EXPECT_EQ(WarningSubject(m, mjWARN_BADQACC, 7), "dof 7 (joint sail_yaw)");
  EXPECT_EQ(WarningSubject(m, mjWARN_BADQVEL, 0), "dof 0 (joint balloon_x)");
  EXPECT_EQ(WarningSubject(m, mjWARN_INERTIA, 5), "dof 5 (joint sail_level_beta)");
  EXPECT_EQ(WarningSubject(m, mjWARN_BADQPOS, 3), "qpos 3 (joint tether_alpha)");
  // an index MuJoCo could not have given: no name invented
  EXPECT_EQ(WarningSubject(m, mjWARN_BADQACC, 99), "dof 99");
  EXPECT_EQ(WarningSubject(m, mjWARN_BADQACC, -1), "dof -1");
}

TEST_F(WarningSubjectTest, ActuatorAndBufferSize) {
  const mjModel* m = sim_.model();
  EXPECT_EQ(WarningSubject(m, mjWARN_BADCTRL, 0), "actuator 0 (rudder)");
  EXPECT_EQ(WarningSubject(m, mjWARN_BADCTRL, 5), "actuator 5");
  EXPECT_EQ(WarningSubject(m, mjWARN_CONTACTFULL, 100), "buffer size 100");
}

TEST_F(WarningSubjectTest, RaisedWarningsReadMjData) {
  mjData* d = sim_.data();
  EXPECT_TRUE(RaisedWarnings(sim_.model(), d).empty());  // a fresh simulation: none
  d->warning[mjWARN_BADQACC].number = 1;
  d->warning[mjWARN_BADQACC].lastinfo = 7;
  d->warning[mjWARN_BADCTRL].number = 3;
  d->warning[mjWARN_BADCTRL].lastinfo = 0;
  const std::vector<MujocoWarning> w = RaisedWarnings(sim_.model(), d);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].type, mjWARN_BADQACC);  // in mjtWarning order
  EXPECT_EQ(w[0].name, "mjWARN_BADQACC");
  EXPECT_EQ(w[0].count, 1);
  EXPECT_EQ(w[0].lastinfo, 7);
  EXPECT_EQ(w[0].subject, "dof 7 (joint sail_yaw)");
  EXPECT_EQ(w[0].Text(),
            "mjWARN_BADQACC at dof 7 (joint sail_yaw), 1 time: " + WarningMeaning(mjWARN_BADQACC));
  EXPECT_EQ(w[1].name, "mjWARN_BADCTRL");
  EXPECT_TRUE(Has(w[1].Text(), "actuator 0 (rudder), 3 times: bad ctrl")) << w[1].Text();
  // never the bare number of the enum
  EXPECT_FALSE(Has(w[0].Text(), "warning 6"));
  d->warning[mjWARN_BADQACC].number = 0;
  d->warning[mjWARN_BADCTRL].number = 0;
}

}  // namespace
}  // namespace stratosat
