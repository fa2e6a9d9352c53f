// Tests of the MuJoCo callbacks and their per-simulation context (src/mujoco/force_callbacks.cc),
// through EngineSim.
//
// mjcb_passive and mjcb_control are process-wide globals; each mjData is found in the registry of
// live contexts by its address and checked against its model and token. So: simulations with
// different parameters must not see each other's (interleaved in one thread, or concurrently in
// two), the callbacks must be put back when the last simulation goes (the ones found before the
// first, not null), a data without a context must get no loads, another model stepped while a
// simulation lives must neither crash nor get our loads whatever its userdata[0] holds (and still
// get the callbacks installed before ours), and the rudder policy must be called exactly once per
// control period with the state at the start of the step.
#include "mujoco/force_callbacks.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "analytic/lagrange_model.h"
#include "control/rudder_policy.h"
#include "model/params.h"
#include "model/state.h"
#include "mujoco/engine_sim.h"
#include "mujoco/mjcf_load.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

constexpr double kDt = 0.1;   // the scenario's RK4 step [s]
constexpr int kSteps = 2000;  // 200 s: long enough for the sail's yaw oscillation (period ~6 s)

// the paper's initial state tilted by 0.01 rad (as validation.h's TiltedStart; that library is not
// linked here), with a sail yaw of 0.1 rad so that the sail and rudder forces are non-zero from
// the start
State Start() {
  State s;
  s.q << 0, 1000, -35000, 0.01, 0.01, 0.1;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

// two different simulations: rudder and wind at the sail both differ
struct SimSetup {
  Params p;
  double delta;
};
SimSetup SetupA() { return {PaperParams(), 0.01}; }
SimSetup SetupB() {
  Params p = PaperParams();
  p.V20 = 8.0;
  return {p, -0.02};
}

// the full MuJoCo state after each step (qpos, qvel, time), for bitwise comparison
using Snapshot = std::array<double, 17>;
Snapshot Take(EngineSim& sim) {
  Snapshot s;
  std::memcpy(s.data(), sim.data()->qpos, 8 * sizeof(double));
  std::memcpy(s.data() + 8, sim.data()->qvel, 8 * sizeof(double));
  s[16] = sim.time();
  return s;
}

std::unique_ptr<EngineSim> Make(const SimSetup& s) {
  auto sim = std::make_unique<EngineSim>(s.p, kDt);
  sim->SetState(Start());
  sim->SetDelta(s.delta);
  return sim;
}

// one simulation alone (the only EngineSim alive)
std::vector<Snapshot> RunAlone(const SimSetup& s) {
  auto sim = Make(s);
  std::vector<Snapshot> out;
  for (int k = 0; k < kSteps; ++k) {
    sim->Step();
    out.push_back(Take(*sim));
  }
  return out;
}

// number of steps whose snapshots differ in any bit
int CountDifferences(const std::vector<Snapshot>& a, const std::vector<Snapshot>& b) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (size_t k = 0; k < a.size(); ++k)
    n += std::memcmp(a[k].data(), b[k].data(), sizeof(Snapshot)) != 0;
  return n;
}

TEST(ForceCallbacksTest, CallbacksNullWithoutSimulations) {
  EXPECT_EQ(mjcb_passive, nullptr);
  EXPECT_EQ(mjcb_control, nullptr);
  {
    EngineSim a(PaperParams(), kDt);
    EXPECT_NE(mjcb_passive, nullptr);
    EXPECT_NE(mjcb_control, nullptr);
    { EngineSim b(PaperParams(), kDt); }
    // b's destruction must not uninstall a's callbacks (reference counted)
    EXPECT_NE(mjcb_passive, nullptr);
    EXPECT_NE(mjcb_control, nullptr);
  }
  EXPECT_EQ(mjcb_passive, nullptr);
  EXPECT_EQ(mjcb_control, nullptr);
}

TEST(ForceCallbacksTest, InterleavedSimulationsAreBitIdenticalToRunsAlone) {
  const std::vector<Snapshot> ref_a = RunAlone(SetupA());
  const std::vector<Snapshot> ref_b = RunAlone(SetupB());
  // the two setups really differ (else the test could not see a context mix-up)
  EXPECT_EQ(CountDifferences(ref_a, ref_b), kSteps);
  std::vector<Snapshot> a_out, b_out;
  {
    auto a = Make(SetupA());
    auto b = Make(SetupB());
    for (int k = 0; k < kSteps; ++k) {
      a->Step();
      b->Step();
      a_out.push_back(Take(*a));
      b_out.push_back(Take(*b));
    }
  }
  const int da = CountDifferences(a_out, ref_a), db = CountDifferences(b_out, ref_b);
  std::cout << "interleaved in one thread, " << kSteps << " steps: steps differing from the run "
            << "alone: A " << da << ", B " << db << "\n";
  // bit-identical: the same operations on the same numbers in the same order
  EXPECT_EQ(da, 0);
  EXPECT_EQ(db, 0);
  EXPECT_EQ(mjcb_passive, nullptr);
  EXPECT_EQ(mjcb_control, nullptr);
}

TEST(ForceCallbacksTest, ConcurrentSimulationsAreBitIdenticalToRunsAlone) {
  const std::vector<Snapshot> ref_a = RunAlone(SetupA());
  const std::vector<Snapshot> ref_b = RunAlone(SetupB());
  std::vector<Snapshot> a_out, b_out;
  {
    // built in this thread, stepped concurrently in two threads that start together
    auto a = Make(SetupA());
    auto b = Make(SetupB());
    std::atomic<int> ready{0};
    auto run = [&ready](EngineSim* sim, std::vector<Snapshot>* out) {
      ++ready;
      while (ready.load() < 2) {
      }
      for (int k = 0; k < kSteps; ++k) {
        sim->Step();
        out->push_back(Take(*sim));
      }
    };
    std::thread ta(run, a.get(), &a_out);
    std::thread tb(run, b.get(), &b_out);
    ta.join();
    tb.join();
  }
  const int da = CountDifferences(a_out, ref_a), db = CountDifferences(b_out, ref_b);
  std::cout << "concurrent in two threads, " << kSteps << " steps: steps differing from the run "
            << "alone: A " << da << ", B " << db << "\n";
  EXPECT_EQ(da, 0);  // bit-identical, as above
  EXPECT_EQ(db, 0);
  EXPECT_EQ(mjcb_passive, nullptr);
  EXPECT_EQ(mjcb_control, nullptr);
}

TEST(ForceCallbacksTest, NoLoadsWithoutContext) {
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  sim.SetDelta(0.05);
  ASSERT_NE(mjcb_passive, nullptr);  // the callbacks are installed while sim lives
  const mjModel* m = sim.model();
  // the simulation's own data gets loads (gravity, buoyancy, aero, rudder)
  mj_forward(m, sim.data());
  double own = 0.0;
  for (int i = 0; i < m->nv; ++i) own = std::max(own, std::fabs(sim.data()->qfrc_passive[i]));
  // a plain mjData of the same model, same state, nothing attached: the callbacks must do nothing
  // (the model has no springs, dampers or fluid, so MuJoCo's own passive force is zero too)
  mjData* plain = mj_makeData(m);
  std::memcpy(plain->qpos, sim.data()->qpos, m->nq * sizeof(mjtNum));
  std::memcpy(plain->qvel, sim.data()->qvel, m->nv * sizeof(mjtNum));
  plain->ctrl[0] = 0.05;
  mj_forward(m, plain);
  double stray = 0.0;
  for (int i = 0; i < m->nv; ++i) stray = std::max(stray, std::fabs(plain->qfrc_passive[i]));
  // a data of this model carrying a copy of the simulation's own userdata (its token): the
  // registry knows data by address, so the copy is still not ours
  mjData* foreign = mj_makeData(m);
  std::memcpy(foreign->qpos, sim.data()->qpos, m->nq * sizeof(mjtNum));
  std::memcpy(foreign->qvel, sim.data()->qvel, m->nv * sizeof(mjtNum));
  foreign->userdata[0] = sim.data()->userdata[0];
  ASSERT_NE(FindContext(m, sim.data()), nullptr);
  EXPECT_EQ(FindContext(m, foreign), nullptr);
  mj_forward(m, foreign);
  double stray_foreign = 0.0;
  for (int i = 0; i < m->nv; ++i) {
    stray_foreign = std::max(stray_foreign, std::fabs(foreign->qfrc_passive[i]));
  }
  std::cout << "max |qfrc_passive|: own context " << own << ", no context " << stray
            << ", the simulation's token copied " << stray_foreign << "\n";
  EXPECT_GT(own, 1.0);  // weights of order 1e3 N: the comparison is not vacuous
  EXPECT_EQ(stray, 0.0);
  EXPECT_EQ(stray_foreign, 0.0);
  mj_deleteData(plain);
  mj_deleteData(foreign);
}

TEST(ForceCallbacksTest, RudderForceVanishesAtZeroIncidence) {
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  sim.SetDelta(0.0);
  // sail point moving east at 30 m/s in a 5 m/s wind, psi = 0.1: beta_S = -0.1 rad
  const double beta_S = sim.Aero().beta_S;
  ASSERT_GT(std::fabs(beta_S), 0.05);
  ASSERT_LT(std::fabs(beta_S), sim.params().delta_max);  // -beta_S inside the rudder's range
  EngineContext* ctx = FindContext(sim.model(), sim.data());
  ASSERT_NE(ctx, nullptr);
  mjData* d = sim.data();
  mj_forward(sim.model(), d);
  auto rudder_qfrc = [&](double delta) {
    std::vector<mjtNum> f(sim.model()->nv, 0.0);
    ApplyRudderLoad(sim.model(), d, *ctx, delta, f.data());
    double mx = 0.0;
    for (double x : f) mx = std::max(mx, std::fabs(x));
    return mx;
  };
  const double at_zero = rudder_qfrc(-beta_S), off = rudder_qfrc(-beta_S + 0.05);
  // through EngineSim: delta = -beta_S gives A_R = 0 and Q = Q(balloon + sail) alone; the oracle
  // is the analytic model's generalized force (virtual work written out, lagrange_model.cc), at
  // the same state and deflection
  sim.SetDelta(-beta_S);
  const AeroLoads a = sim.Aero();
  const Vec6 Q = sim.GeneralizedForce();
  const LagrangeModel model(sim.params());
  const State st = sim.GetState();
  const Vec6 Q_analytic = model.GeneralizedForce(st.q, st.qd, -beta_S);
  std::cout << "beta_S = " << beta_S << " rad; rudder max |qfrc| at delta = -beta_S: " << at_zero
            << ", at delta = -beta_S + 0.05: " << off << "; A_R = (" << a.A_R[0] << ", " << a.A_R[1]
            << ")\n";
  // exactly zero: incidence delta + beta_S = -beta_S + beta_S with the same beta_S (same state,
  // same operations), so every force component is a product with an exact 0
  EXPECT_EQ(at_zero, 0.0);
  EXPECT_EQ(a.A_R[0], 0.0);
  EXPECT_EQ(a.A_R[1], 0.0);
  // and non-zero off zero incidence: Q_S S_R C_RC 0.05 = 1.7 N, times the 15 km lever arm in the
  // tether angles' components (2.5e4 N m)
  EXPECT_GT(off, 1.0);
  // engine and analytic model agree to rounding: measured |dQ_i| <= 2.6e-16 |Q_i|; 2e-13 |Q_i|
  // (1000x) allows another compiler's or libm's rounding, 1e-12 (N or N m) is the floor for the
  // components that are exactly zero at this state (no airflow across x); a wrong lever arm, sign
  // or a rudder force left at zero incidence would be O(1) relative
  for (int i = 0; i < 6; ++i) {
    std::cout << "Q[" << i << "] engine " << Q[i] << ", analytic " << Q_analytic[i] << "\n";
    EXPECT_NEAR(Q[i], Q_analytic[i], 2e-13 * std::fabs(Q_analytic[i]) + 1e-12) << i;
  }
  EXPECT_GT(std::fabs(Q_analytic[kBeta]), 1e4);  // the sail's force acts: not a vacuous comparison
}

// a rudder policy that records its calls and returns a different delta each time
class CountingPolicy : public RudderPolicy {
 public:
  double Update(double t, const State& s) override {
    times.push_back(t);
    states.push_back(s);
    return DeltaOfCall(static_cast<int>(times.size()));
  }
  static double DeltaOfCall(int n) { return 0.001 * n; }  // [rad], inside the range
  int calls() const { return static_cast<int>(times.size()); }
  std::vector<double> times;
  std::vector<State> states;
};

bool SameBits(const State& a, const State& b) {
  return std::memcmp(a.q.data(), b.q.data(), 6 * sizeof(double)) == 0 &&
         std::memcmp(a.qd.data(), b.qd.data(), 6 * sizeof(double)) == 0;
}

void CheckPolicyCalls(int control_every, int steps) {
  SCOPED_TRACE("control_every = " + std::to_string(control_every));
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  CountingPolicy policy;
  sim.SetPolicy(&policy, control_every);
  std::vector<State> before;
  std::vector<double> t_before;
  for (int k = 0; k < steps; ++k) {
    before.push_back(sim.GetState());
    t_before.push_back(sim.time());
    sim.Step();
    // one call at the start of every control period, none at the RK4 stages in between
    const int want = k / control_every + 1;
    ASSERT_EQ(policy.calls(), want) << "after step " << k;
    // the delta of the period's call is held until the next call
    EXPECT_EQ(sim.Delta(), CountingPolicy::DeltaOfCall(want)) << "after step " << k;
  }
  std::cout << "control_every = " << control_every << ": " << policy.calls() << " calls in "
            << steps << " steps\n";
  EXPECT_EQ(policy.calls(), (steps + control_every - 1) / control_every);
  for (int c = 0; c < policy.calls(); ++c) {
    const int k = c * control_every;  // the step that starts period c
    // the state and time at the start of that step, bit for bit
    EXPECT_TRUE(SameBits(policy.states[c], before[k])) << "call " << c;
    EXPECT_EQ(policy.times[c], t_before[k]) << "call " << c;
  }
}

TEST(ForceCallbacksTest, PolicyCalledOncePerStep) { CheckPolicyCalls(1, 20); }

TEST(ForceCallbacksTest, PolicyCalledOncePerControlPeriod) { CheckPolicyCalls(5, 23); }

TEST(ForceCallbacksTest, ConstantPolicyEqualsSetDelta) {
  // the held delta of a policy is the same input as a delta set once: bit-identical trajectories
  const SimSetup s = SetupA();
  const std::vector<Snapshot> ref = RunAlone(s);
  EngineSim sim(s.p, kDt);
  sim.SetState(Start());
  ConstantRudder policy(s.delta);
  sim.SetPolicy(&policy, 3);
  std::vector<Snapshot> out;
  for (int k = 0; k < kSteps; ++k) {
    sim.Step();
    out.push_back(Take(sim));
  }
  EXPECT_EQ(CountDifferences(out, ref), 0);
}

// a small foreign model with `nuserdata` slots: a hinge with a spring, so MuJoCo's own passive
// force is known (-k q); nothing of ours
ModelPtr ForeignModel(int nuserdata) {
  const std::string xml =
      "<mujoco><size nuserdata=\"" + std::to_string(nuserdata) +
      "\"/><worldbody><body><joint name=\"j\" type=\"hinge\" stiffness=\"2\"/>"
      "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body></worldbody>"
      "<actuator><general joint=\"j\" ctrllimited=\"true\" ctrlrange=\"-1 1\"/></actuator>"
      "</mujoco>";
  return LoadMjcfText(xml, "foreign model");
}

TEST(ForceCallbacksTest, ForeignModelsWithAnyUserdataGetNoLoads) {
  EngineSim sim(PaperParams(), kDt);
  sim.SetState(Start());
  // what userdata[0] of a foreign data may hold: nothing, our own live token (copied), a pointer to
  // freed memory, all bits set, NaN, a small integer
  double token;
  std::memcpy(&token, &sim.data()->userdata[0], sizeof token);
  EngineContext* freed = new EngineContext;
  const std::uintptr_t dangling = reinterpret_cast<std::uintptr_t>(freed);  // kept as a number
  delete freed;
  std::vector<double> values = {0.0, token, -1.0, std::nan(""), 3.0};
  double bits;
  std::memcpy(&bits, &dangling, sizeof bits);
  values.push_back(bits);
  const unsigned long long all_ones = ~0ull;
  std::memcpy(&bits, &all_ones, sizeof bits);
  values.push_back(bits);
  for (int nuserdata : {0, 1, 4}) {
    const ModelPtr m = ForeignModel(nuserdata);
    for (double v : values) {
      SCOPED_TRACE("nuserdata " + std::to_string(nuserdata));
      mjData* d = mj_makeData(m.get());
      for (int i = 0; i < nuserdata; ++i) d->userdata[i] = v;
      d->qpos[0] = 0.5;
      EXPECT_EQ(FindContext(m.get(), d), nullptr);
      for (int k = 0; k < 3; ++k) mj_step(m.get(), d);
      mj_forward(m.get(), d);
      // the spring's force alone: -k q, computed by MuJoCo from the same qpos
      EXPECT_EQ(d->qfrc_passive[0], -2.0 * d->qpos[0]);
      mj_deleteData(d);
    }
  }
  // and our simulation is untouched by all that
  EXPECT_NO_THROW(sim.Step());
}

int g_prev_passive_calls = 0, g_prev_control_calls = 0;
void PrevPassive(const mjModel*, mjData*) { ++g_prev_passive_calls; }
void PrevControl(const mjModel*, mjData*) { ++g_prev_control_calls; }

TEST(ForceCallbacksTest, ReleaseRestoresThePreviousCallbacksWhichStillServeOtherData) {
  mjcb_passive = PrevPassive;
  mjcb_control = PrevControl;
  {
    // (compiling a model runs the callbacks on the compiler's own mjData: those are foreign and
    // reach the previous callbacks, so the counts start after the set-up)
    EngineSim sim(PaperParams(), kDt);
    const ModelPtr m = ForeignModel(1);
    mjData* d = mj_makeData(m.get());
    EXPECT_NE(mjcb_passive, PrevPassive);
    EXPECT_NE(mjcb_control, PrevControl);
    g_prev_passive_calls = g_prev_control_calls = 0;
    sim.SetState(Start());
    sim.Step();
    // our own data never reaches the previous callbacks
    EXPECT_EQ(g_prev_passive_calls, 0);
    EXPECT_EQ(g_prev_control_calls, 0);
    // a foreign data reaches them through ours
    mj_step(m.get(), d);
    mj_deleteData(d);
    EXPECT_EQ(g_prev_passive_calls, 1);  // the foreign model integrates with Euler: one stage
    EXPECT_EQ(g_prev_control_calls, 1);
    { EngineSim second(PaperParams(), kDt); }
    EXPECT_NE(mjcb_passive, PrevPassive);  // still ours while sim lives
  }
  EXPECT_EQ(mjcb_passive, PrevPassive);
  EXPECT_EQ(mjcb_control, PrevControl);
  mjcb_passive = nullptr;
  mjcb_control = nullptr;
}

void LaterPassive(const mjModel*, mjData*) {}

TEST(ForceCallbacksTest, ReleaseLeavesACallbackInstalledByOthersAfterUs) {
  {
    EngineSim sim(PaperParams(), kDt);
    mjcb_passive = LaterPassive;  // someone replaced ours while sim lived
  }
  EXPECT_EQ(mjcb_passive, LaterPassive);
  EXPECT_EQ(mjcb_control, nullptr);
  mjcb_passive = nullptr;
}

}  // namespace
}  // namespace stratosat
