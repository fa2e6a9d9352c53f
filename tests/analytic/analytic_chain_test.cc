// The analytic engine of the segmented tether (analytic/analytic_chain.h): energy conservation,
// one segment against the rigid analytic plant, and the whole flight against MuJoCo's chain
// (mujoco/chain_sim.h) in a sheared, changing air with the segments' drag.
#include "analytic/analytic_chain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analytic/analytic_plant.h"
#include "env/environment.h"
#include "mujoco/chain_sim.h"
#include "support/test_air.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

State Tilted() {
  State s;
  s.q << 0, 1000, -35000, 0.01, 0.01, 0;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

std::shared_ptr<const Air> PaperAir(const Params& p) { return Environment::Paper(p, Tilted()); }

TEST(AnalyticChain, ConservesEnergyWithoutDragAndDamping) {
  // the energy test on this engine: no drag, no aero, open loop, 2000 s at the default
  // step 0.1 s, the paper's constant gravities and buoyancy; N = 20 and 80
  const Params& p = PaperParams();
  for (int n : {20, 80}) {
    ChainSpec spec;
    spec.segments = n;
    AnalyticChain c(p, spec, 0.1, PaperAir(p));
    c.SetLoads(kChainGravityBuoyancy);
    State s = Tilted();
    s.qd[kX] = 0;
    c.SetStraightState(s);
    const double e0 = c.Energy();
    State rest = s;
    rest.q[kAlpha] = rest.q[kBeta] = 0;
    AnalyticChain r(p, spec, 0.1, PaperAir(p));
    r.SetStraightState(rest);
    const double swing = e0 - r.Energy();
    double drift = 0;
    for (int k = 0; k < 20000; ++k) {
      c.Step(0.0);
      if (k % 100 == 99) drift = std::max(drift, std::fabs(c.Energy() - e0));
    }
    std::printf("N = %d: swing %.6g J, max drift over 2000 s %.3g J (%.3g relative)\n", n, swing,
                drift, drift / swing);
    ASSERT_GT(swing, 0);
    // the bound. N = 80 is the largest of the study that 0.1 s steps: its
    // fastest transverse mode, the zigzag of rods turning about their centres,
    // 2 sqrt(3 T / (m_seg L)) = 16 rad/s, is within RK4's stability limit 2.8 / 0.1 s (N = 160's
    // 32 rad/s is not)
    EXPECT_LT(drift / swing, 1e-6);
  }
}

TEST(AnalyticChain, OneSegmentIsTheRigidPlant) {
  // N = 1 in the paper's world against the rigid analytic plant (analytic_plant.h), open loop
  // 2000 s: the same mechanical system in the same coordinates, the same RK4
  const Params& p = PaperParams();
  const double dt = 0.1, delta = 0.01;
  auto air = PaperAir(p);
  AnalyticChain c(p, ChainSpec{}, dt, air);
  c.SetStraightState(Tilted());
  AnalyticPlant rigid(p, air, TetherDragSettings{});
  State s = Tilted();
  double max_dy = 0, max_dpsi = 0;
  for (int k = 0; k < 20000; ++k) {
    c.Step(delta);
    s = Rk4Step(rigid, k * dt, s, delta, dt);
    max_dy = std::max(max_dy, std::fabs(c.q()[1] - s.q[kY]));
    max_dpsi = std::max(max_dpsi, std::fabs(c.q()[c.dynamics().PsiIndex()] - s.q[kPsi]));
  }
  std::printf("N = 1 against the rigid plant, 2000 s: max |dy| %.3g m, max |dpsi| %.3g rad\n",
              max_dy, max_dpsi);
  // the bound for N = 1; what is left is the rounding of two algorithms
  EXPECT_LE(max_dy, 1e-6);
  EXPECT_LE(max_dpsi, 1e-9);
}

TEST(AnalyticChain, FliesAsMujocosChain) {
  // engine against analytic for the segmented tether: N = 5, every load on (weights in a gravity
  // falling with height, balloon drag, sail and rudder, the segments' drag in a sheared wind whose
  // density and direction change with height and time: support/test_air.h), open loop with the
  // rudder at 0.02 rad, 2000 s at 0.1 s; inextensible, and stretching (EA = 7.85e4 N, a 1 mm
  // aramid line, damping ratio 0.1)
  const Params& p = PaperParams();
  for (double EA : {0.0, 7.85e4}) {
    ChainSpec spec;
    spec.segments = 5;
    spec.EA = EA;
    spec.stretch_damping_ratio = 0.1;
    const double dt = 0.1, delta = 0.02;
    auto air = std::make_shared<SmoothTestAir>(p.B);
    AnalyticChain a(p, spec, dt, air);
    ChainSim m(p, spec, dt);
    a.SetLoads(kChainAllLoads);
    m.SetLoads(kChainAllLoads);
    m.SetAir(air);
    a.SetStraightState(Tilted());
    m.SetStraightState(Tilted());
    m.SetDelta(delta);
    double worst = 0, worst_psi = 0, worst_tension = 0;
    for (int k = 0; k < 20000; ++k) {
      a.Step(delta);
      m.Step();
      const std::vector<Vec3> ra = a.NodePositions(), rm = m.NodePositions();
      for (size_t i = 0; i < ra.size(); ++i) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(ra[i][c] - rm[i][c]));
      }
      worst_psi = std::max(worst_psi, std::fabs(a.Kinematics().psi - m.Kinematics().psi));
      if (k % 1000 == 999) {
        worst_tension = std::max(worst_tension, std::fabs(a.Report().top_tension - m.TopTension()));
      }
    }
    const std::vector<Vec3> r = a.NodePositions();
    std::printf(
        "N = 5, EA %.3g, 2000 s: max node distance %.3g m, max |dpsi| %.3g rad, max |dT| %.3g N; "
        "the sail %.1f m east of the balloon, %.2f m below it\n",
        EA, worst, worst_psi, worst_tension, r.back()[0] - r.front()[0],
        r.back()[2] - r.front()[2]);
    // rounding grown over 20000 steps of two different algorithms (measured: MuJoCo's own N = 1
    // chain against its rigid engine leaves 3e-9 m, chain_sim_test), and the axial inertia of the
    // segments that only MuJoCo has (2e-11 of their inertia across)
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst_psi, 1e-9);
    EXPECT_LT(worst_tension, 1e-6);
  }
}

TEST(AnalyticChain, ExtensibleTetherStartsAtItsStaticStretch) {
  // as chain_sim_test's: hanging still from a fixed balloon, each slide opened by the weight below
  // it over k = EA / L is an equilibrium
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 10;
  spec.EA = 7.85e4;
  spec.stretch_damping_ratio = 0.1;
  spec.fixed_balloon = true;
  State s;
  s.q[kZ] = -35000;
  AnalyticChain c(p, spec, 0.1, Environment::Paper(p, s));
  c.SetLoads(kChainGravityBuoyancy);
  c.SetStraightState(s);
  const int n = spec.segments;
  const double k = spec.EA / (p.l / n);
  double stretch = 0;
  for (int i = 0; i < n; ++i) stretch += (p.m_T / n * p.g_T * (n - i) + p.m_S * p.g_S) / k;
  for (int step = 0; step < 1000; ++step) c.Step(0.0);
  const std::vector<Vec3> r = c.NodePositions();
  const double weight = p.m_T * p.g_T + p.m_S * p.g_S;
  std::printf("stretch %.6f m, length %.6f m, top tension %.9f N (weight %.9f N)\n", stretch,
              r.back()[2] - r.front()[2], c.Report().top_tension, weight);
  // after 100 s nothing has moved beyond rounding (positions of 3.5e4 m carry 1e-11 m)
  EXPECT_NEAR(r.back()[2] - r.front()[2], p.l + stretch, 1e-6);
  EXPECT_NEAR(c.Report().top_tension, weight, 1e-9 * weight);
}

}  // namespace
}  // namespace stratosat
