// Tests of MuJoCo's warning and error handlers while simulations live (src/mujoco/mujoco_messages.cc)
//
// Without handlers MuJoCo 2.2.2 appends every warning to MUJOCO_LOG.TXT in the current folder. So:
// a simulation that makes MuJoCo warn must leave no MUJOCO_LOG.TXT in the working folder and keep
// the warning's text; a warning belongs to the thread that raised it; an mju_error becomes a
// MujocoError that reaches the caller of Step() (thrown from deep inside mj_step) and leaves the
// simulation as it was; the handlers found before the first simulation are put back after the
// last one, and a handler installed before ours still hears the warnings.
#include "mujoco/mujoco_messages.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <thread>

#include "model/params.h"
#include "model/state.h"
#include "mujoco/engine_sim.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

constexpr double kDt = 0.1;  // the scenario's RK4 step [s]

State Start() {
  State s;
  s.q << 0, 1000, -35000, 0.01, 0.01, 0.1;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

// runs the test body in a fresh empty folder as the working directory, and goes back after
class InTempFolder {
 public:
  InTempFolder() : previous_(std::filesystem::current_path()) {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() /
           ("stratosat_mujoco_messages_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    std::filesystem::current_path(dir_);
  }
  ~InTempFolder() {
    std::filesystem::current_path(previous_);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  InTempFolder(const InTempFolder&) = delete;
  InTempFolder& operator=(const InTempFolder&) = delete;
  bool HasMujocoLog() const { return std::filesystem::exists(dir_ / "MUJOCO_LOG.TXT"); }

 private:
  std::filesystem::path previous_, dir_;
};

TEST(MujocoMessagesTest, WithoutOurHandlersMuJoCoWritesItsLogHere) {
  // the premise of the next test: MuJoCo's default handler writes MUJOCO_LOG.TXT into the working
  // folder, so a test that looks for the file there can see a handler that is missing
  ASSERT_EQ(mju_user_warning, nullptr);
  InTempFolder folder;
  mju_warning("stratosat test: expected warning, printed by MuJoCo's default handler");
  EXPECT_TRUE(folder.HasMujocoLog());
}

TEST(MujocoMessagesTest, DivergingStepWritesNoLogAndKeepsTheWarning) {
  InTempFolder folder;
  const unsigned long before = MujocoWarningCount();
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  // a NaN deflection: MuJoCo warns of a bad ctrl, then of a bad qacc (the rudder force is NaN),
  // and resets the data (mj_checkAcc)
  sim.SetDelta(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NO_THROW(sim.Step());  // MuJoCo's own reset is a divergence, not a misuse of the binding
  const mjData* d = sim.data();
  std::cout << "warnings: " << MujocoWarningCount() - before << ", last: " << sim.last_warning()
            << "\n";
  EXPECT_GT(d->warning[mjWARN_BADCTRL].number + d->warning[mjWARN_BADQACC].number, 0);
  EXPECT_GE(MujocoWarningCount() - before, 1u);
  EXPECT_EQ(sim.last_warning(), LastMujocoWarning());
  // mju_warningText's words (engine_util_misc.c) and the time mj_warning appends
  EXPECT_NE(sim.last_warning().find("Nan, Inf or huge value in Q"), std::string::npos)
      << sim.last_warning();
  EXPECT_NE(sim.last_warning().find("Time ="), std::string::npos) << sim.last_warning();
  EXPECT_FALSE(folder.HasMujocoLog());
  // after MuJoCo's reset the binding still works: a new state and a finite delta step normally
  sim.SetState(Start());
  sim.SetDelta(0.01);
  EXPECT_NO_THROW(sim.Step());
  EXPECT_TRUE(std::isfinite(sim.GetState().q[kY]));
  EXPECT_FALSE(folder.HasMujocoLog());
}

TEST(MujocoMessagesTest, WarningsArePerThread) {
  EngineSim sim(PaperParams(), kDt);  // installs the handlers
  const unsigned long mine = MujocoWarningCount();
  const std::string my_last = LastMujocoWarning();
  unsigned long theirs = 0;
  std::string their_last;
  std::thread t([&] {
    mju_warning("warning from another thread");
    theirs = MujocoWarningCount();
    their_last = LastMujocoWarning();
  });
  t.join();
  EXPECT_EQ(theirs, 1u);  // a new thread starts at 0
  EXPECT_EQ(their_last, "warning from another thread");
  EXPECT_EQ(MujocoWarningCount(), mine);
  EXPECT_EQ(LastMujocoWarning(), my_last);
}

int g_test_warnings = 0;
void TestWarningHandler(const char*) { ++g_test_warnings; }
void TestErrorHandler(const char*) {}

TEST(MujocoMessagesTest, PreviousHandlersAreCalledAndRestored) {
  mju_user_warning = TestWarningHandler;
  mju_user_error = TestErrorHandler;
  g_test_warnings = 0;
  {
    EngineSim sim(PaperParams(), kDt);
    EXPECT_NE(mju_user_warning, TestWarningHandler);
    EXPECT_NE(mju_user_error, TestErrorHandler);
    const unsigned long before = MujocoWarningCount();
    mju_warning("heard by both");
    EXPECT_EQ(MujocoWarningCount(), before + 1);
    EXPECT_EQ(g_test_warnings, 1);  // the handler installed before ours still hears it
    { EngineSim second(PaperParams(), kDt); }
    EXPECT_NE(mju_user_warning, TestWarningHandler);  // not restored while a simulation lives
  }
  EXPECT_EQ(mju_user_warning, TestWarningHandler);
  EXPECT_EQ(mju_user_error, TestErrorHandler);
  mju_user_warning = nullptr;
  mju_user_error = nullptr;
}

TEST(MujocoMessagesTest, MujocoErrorReachesTheCallerOfStepFromDeepInside) {
  InTempFolder folder;
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  sim.SetDelta(0.01);
  sim.Step();
  const State before = sim.GetState();
  const double t_before = sim.time();
  // a full mjData stack: the first mj_stackAlloc of the step's first mj_forward calls mju_error
  // ("Stack overflow"), several C frames below mj_step
  sim.data()->pstack = sim.data()->nstack;
  try {
    sim.Step();
    ADD_FAILURE() << "no MujocoError";
  } catch (const MujocoError& e) {
    std::cout << e.what() << "\n";
    EXPECT_NE(std::string(e.what()).find("Stack overflow"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(folder.HasMujocoLog());
  // the simulation is where it was and steps on exactly as one that never failed
  const State after = sim.GetState();
  EXPECT_EQ(std::memcmp(after.q.data(), before.q.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(std::memcmp(after.qd.data(), before.qd.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(sim.time(), t_before);
  EngineSim ref(PaperParams(), kDt);
  ref.SetState(Start());
  ref.SetDelta(0.01);
  ref.Step();
  ref.Step();
  sim.Step();
  EXPECT_EQ(std::memcmp(sim.data()->qpos, ref.data()->qpos, 8 * sizeof(mjtNum)), 0);
  EXPECT_EQ(std::memcmp(sim.data()->qvel, ref.data()->qvel, 8 * sizeof(mjtNum)), 0);
}

TEST(MujocoMessagesTest, HandlersNullAgainAfterTheLastSimulation) {
  { EngineSim sim(PaperParams(), kDt); }
  EXPECT_EQ(mju_user_warning, nullptr);
  EXPECT_EQ(mju_user_error, nullptr);
}

}  // namespace
}  // namespace stratosat
