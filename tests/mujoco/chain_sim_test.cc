// The segmented tether's simulation (mujoco/chain_sim.h): its O(N) generalized forces against
// MuJoCo's own mj_applyFT, N = 1 against the rigid engine, and the sail kept level.
#include "mujoco/chain_sim.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "analytic/cable_equilibrium.h"
#include "analytic/hanging_chain_modes.h"
#include "mujoco/engine_sim.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// the validation's tilted start (validation.cc): 1 km south, moving east at 30 m/s, tether
// tilted 0.01 rad in alpha and beta
// a uniform air: one density, one wind, Table 1's gravities and buoyancy
class UniformAir : public Air {
 public:
  UniformAir(const Params& p, double rho, const Vec3& wind) : p_(p), rho_(rho), wind_(wind) {}
  Surroundings AtBodies(double, const Vec3&, const Vec3&, const Vec3&) const override {
    Surroundings s = PaperSurroundings(p_);
    s.rho_B = s.rho_S = rho_;
    s.wind_B = s.wind_S = wind_;
    return s;
  }
  double DensityAt(double, const Vec3&) const override { return rho_; }
  Vec3 WindAt(double, const Vec3&) const override { return wind_; }
  const std::vector<double>& Kinks() const override { return kinks_; }

 private:
  Params p_;
  double rho_;
  Vec3 wind_;
  std::vector<double> kinks_;
};

State Tilted() {
  State s;
  s.q << 0, 1000, -35000, 0.01, 0.01, 0;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

TEST(ChainSim, WrenchesMatchMujocoApplyFT) {
  ChainSpec spec;
  spec.segments = 7;
  spec.EA = 1e5;
  ChainSim sim(PaperParams(), spec, 0.1);
  State s = Tilted();
  s.qd[kAlpha] = 1e-3;
  sim.SetStraightState(s);
  mjData* d = sim.data();
  const mjModel* m = sim.model();
  // bend the chain so that every joint matters
  for (int i = 0; i < m->nq; ++i) d->qpos[i] += 0.01 * std::sin(1.0 + i);
  mj_forward(m, d);
  std::vector<mjtNum> mine(m->nv), theirs(m->nv);
  double worst = 0, scale = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const double f[3] = {1.0 + b, -2.0, 0.5 * b};
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = d->xipos[3 * b + i] + 3.0 * (i + 1);
    std::fill(mine.begin(), mine.end(), 0.0);
    std::fill(theirs.begin(), theirs.end(), 0.0);
    sim.AddWrenchForTest(b, f, p, mine.data());
    const double zero[3] = {0, 0, 0};
    mjtNum ff[3] = {f[0], f[1], f[2]}, tt[3] = {zero[0], zero[1], zero[2]},
           pp[3] = {p[0], p[1], p[2]};
    mj_applyFT(m, d, ff, tt, pp, b, theirs.data());
    for (int j = 0; j < m->nv; ++j) {
      worst = std::max(worst, std::fabs(mine[j] - theirs[j]));
      scale = std::max(scale, std::fabs(theirs[j]));
    }
  }
  // both compute the same sums of products of numbers of size 1e4-1e5 (moments over 15 km):
  // rounding of order 1e-16 of the largest term
  EXPECT_LT(worst, 1e-11 * scale) << "scale " << scale;
}

TEST(ChainSim, OneSegmentIsTheRigidModel) {
  // the first test: N = 1, inextensible, no tether drag, open loop 2000 s at the rigid
  // engine's default step; max |dy| <= 1e-6 m
  const Params& p = PaperParams();
  const double dt = 0.1, delta = 0.01;
  ChainSim chain(p, ChainSpec{}, dt);
  EngineSim rigid(p, dt);
  chain.SetStraightState(Tilted());
  rigid.SetState(Tilted());
  chain.SetDelta(delta);
  rigid.SetDelta(delta);
  double max_dy = 0, max_dx = 0, max_dalpha = 0, max_dbeta = 0, max_dpsi = 0, max_heading = 0;
  for (int k = 0; k < 20000; ++k) {
    chain.Step();
    rigid.Step();
    const State a = chain.Observe(), b = rigid.GetState();
    max_dx = std::max(max_dx, std::fabs(a.q[kX] - b.q[kX]));
    max_dy = std::max(max_dy, std::fabs(a.q[kY] - b.q[kY]));
    max_dalpha = std::max(max_dalpha, std::fabs(a.q[kAlpha] - b.q[kAlpha]));
    max_dbeta = std::max(max_dbeta, std::fabs(a.q[kBeta] - b.q[kBeta]));
    // the yaw hinge (qpos 7 for N = 1, the rigid model's layout: chain_mjcf_test) against the
    // rigid model's psi, and the observed heading of the sail's x axis against the hinge
    const double hinge = chain.data()->qpos[7];
    max_dpsi = std::max(max_dpsi, std::fabs(hinge - b.q[kPsi]));
    max_heading = std::max(max_heading, std::fabs(a.q[kPsi] - hinge));
  }
  std::printf(
      "N=1 vs rigid, 2000 s open loop: max|dx| %.3g m, max|dy| %.3g m, max|dalpha| %.3g, "
      "max|dbeta| %.3g, max|dpsi| %.3g rad; heading - yaw hinge %.3g rad\n",
      max_dx, max_dy, max_dalpha, max_dbeta, max_dpsi, max_heading);
  // the bound: the same mechanical system in the same coordinates, stepped by the same
  // RK4; what remains is rounding (the rigid engine matches the analytic model to 2e-13 m)
  EXPECT_LE(max_dy, 1e-6);
  // the same at 1e-9 rad in the angles: rounding grown over 20000 steps, far below any model error
  EXPECT_LE(max_dbeta, 1e-9);
  EXPECT_LE(max_dpsi, 1e-9);
  // the observed yaw is the sail's heading; for one segment the gimbal never turns about the
  // vertical, so it is the hinge angle to rounding (measured 1.6e-12 rad)
  EXPECT_LE(max_heading, 1e-9);
}

TEST(ChainSim, SailStaysLevel) {
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 10;
  ChainSim sim(p, spec, 0.1);
  State s = Tilted();
  s.q[kBeta] = 0;
  s.qd[kX] = p.V35;
  sim.SetStraightState(s);
  sim.SetDelta(0.0);
  double tilt_plane = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.Step();
    tilt_plane = std::max(tilt_plane, sim.MaxLevelTilt());
  }
  // in the vertical x-z plane nothing turns the sail off the vertical: level to rounding
  EXPECT_LT(tilt_plane, 1e-12);
  sim.SetStraightState(Tilted());
  double tilt_3d = 0, angle = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.Step();
    tilt_3d = std::max(tilt_3d, sim.MaxLevelTilt());
    const State o = sim.Observe();
    angle = std::max(angle, std::hypot(o.q[kAlpha], o.q[kBeta]));
  }
  std::printf("level tilt: in plane %.3g rad, 3D %.3g rad at angles up to %.3g rad\n", tilt_plane,
              tilt_3d, angle);
  // out of the plane the free gimbal keeps it level too (chain_mjcf.h); what is left is the
  // rounding of MuJoCo's mass matrix factorization, whose entries of 1e12 kg m^2 carry 1e-4 kg m^2
  // against the sail's J_z = 227 kg m^2: 4e-7 of the level hinges' accelerations (measured 1.5e-8
  // rad). The constrained tree of before left 2e-7 rad, second order in the angles.
  EXPECT_LT(tilt_3d, 1e-7);
}

TEST(ChainSim, ConservesEnergyWithoutDragAndDamping) {
  // the energy test: no drag, no damping, no aero, open loop, 2000 s at the default step;
  // the paper's world (constant gravities, the buoyancy balance), a tilted start that swings
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 10;  // ten segments: nine inner nodes and their modes (N = 20 measured 1.6e-8)
  ChainSim sim(p, spec, 0.1);
  sim.SetLoads(kChainGravityBuoyancy);
  State s = Tilted();
  s.qd[kX] = 0;
  sim.SetStraightState(s);
  const double e0 = sim.Energy();
  // the swing's energy: the start's potential above the hanging rest, (1 - cos) of the tilt
  State rest = s;
  rest.q[kAlpha] = rest.q[kBeta] = 0;
  ChainSim at_rest(p, spec, 0.1);
  at_rest.SetStraightState(rest);
  const double swing = e0 - at_rest.Energy();
  double drift = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.Step();
    if (k % 100 == 99) drift = std::max(drift, std::fabs(sim.Energy() - e0));
  }
  std::printf("energy: swing %.6g J, max drift over 2000 s %.3g J (%.3g relative)\n", swing, drift,
              drift / swing);
  ASSERT_GT(swing, 0);
  EXPECT_LT(drift / swing, 1e-6);  // the bound
}

// the lowest in-plane (x-z) frequencies of the chain hanging from a fixed balloon: the generalized
// eigenproblem K v = omega^2 M v in the relative alpha angles (the sail's level hinge follows their
// sum), M from MuJoCo's mass matrix, K the Hessian of ChainSim::Energy's potential by central
// differences at the hanging rest
std::vector<double> ChainFrequencies(const Params& p, int n, int count) {
  ChainSpec spec;
  spec.segments = n;
  spec.fixed_balloon = true;
  ChainSim sim(p, spec, 0.1);
  State rest;
  rest.q[kZ] = -35000;
  sim.SetStraightState(rest);
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const int nv = m->nv;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nv, n);
  std::vector<int> qa(n);
  const int level = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "sail_level_alpha")];
  for (int i = 0; i < n; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ChainJointName(i, "alpha").c_str());
    qa[i] = m->jnt_qposadr[j];
    G(m->jnt_dofadr[j], i) = 1;
    G(m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "sail_level_alpha")], i) = 1;
  }
  mj_forward(m, d);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
  mj_fullM(m, M.data(), d->qM);
  const Eigen::MatrixXd Mr = G.transpose() * M * G;
  auto V = [&](int i, double hi, int j, double hj) {
    mju_zero(d->qpos, m->nq);
    mju_zero(d->qvel, m->nv);
    d->qpos[qa[i]] += hi;
    d->qpos[qa[j]] += hj;
    d->qpos[level] = hi + hj;
    return sim.Energy();
  };
  const double h = 1e-4;  // rad: the Hessian's truncation h^2 ~ 1e-8, its rounding 1e-16 V / h^2
  Eigen::MatrixXd K(n, n);
  const double v0 = V(0, 0, 0, 0);
  for (int i = 0; i < n; ++i) {
    K(i, i) = (V(i, h, i, 0) - 2 * v0 + V(i, -h, i, 0)) / (h * h);
    for (int j = 0; j < i; ++j) {
      K(i, j) = K(j, i) =
          (V(i, h, j, h) - V(i, h, j, -h) - V(i, -h, j, h) + V(i, -h, j, -h)) / (4 * h * h);
    }
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Mr);
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(std::sqrt(es.eigenvalues()[k]));
  return w;
}

TEST(ChainSim, LateralFrequenciesMatchTheHangingChain) {
  // the small-oscillation test: the chain with its end mass, no wind, against the Bessel
  // solution of the continuous chain (hanging_chain_modes.h), first three modes, N = 50; one
  // uniform gravity (the sail's) for both
  Params p = PaperParams();
  p.g_T = p.g_S;
  const std::vector<double> exact = HangingChainFrequencies(p.m_T / p.l, p.l, p.m_S, p.g_S, 3);
  double prev = 1e300;
  for (int n : {10, 20, 50}) {
    const std::vector<double> w = ChainFrequencies(p, n, 3);
    double worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(w[k] / exact[k] - 1));
    std::printf(
        "N = %d: omega %.6f %.6f %.6f rad/s (continuous %.6f %.6f %.6f), worst rel err "
        "%.2e\n",
        n, w[0], w[1], w[2], exact[0], exact[1], exact[2], worst);
    if (n == 50) {
      EXPECT_LT(worst, 0.01);  // the bound
    }
    EXPECT_LT(worst, prev);  // falling with N
    prev = worst;
  }
}

TEST(ChainSim, FastestLateralModeIsBelowTheStepLimitEstimate) {
  // the step-stability estimate of the segmented tether's fastest transverse mode
  // (control/step_stability.h, tether_zigzag: omega^2 = 12 T / (m L) with the top's tension)
  // against the largest in-plane eigenfrequency of the hanging chain's linearization
  Params p = PaperParams();
  p.g_T = p.g_S;
  for (int n : {10, 20, 40}) {
    const std::vector<double> w = ChainFrequencies(p, n, n);
    const double L = p.l / n, m = p.m_T / n;
    const double estimate = std::sqrt(12.0 * (p.m_T * p.g_T + p.m_S * p.g_S) / (m * L));
    std::printf("N = %d: fastest lateral mode %.4f rad/s, estimate %.4f rad/s (%.3f)\n", n,
                w.back(), estimate, w.back() / estimate);
    // an upper bound (the tension falls from the top's to the sail's weight, 0.80 of it, down the
    // chain), and a close one: within 15% (the zigzag's local tension near the top)
    EXPECT_LE(w.back(), estimate);
    EXPECT_GT(w.back(), 0.85 * estimate);
  }
}

TEST(ChainSim, ExtensibleTetherStartsAtItsStaticStretch) {
  // EA = 7.85e4 N (a 1 mm aramid line, E ~ 100 GPa): hanging still, each segment stretched by the
  // weight below it over k = EA / L, W_i = m_seg g_T (N - i) + m_S g_S (chain_sim.h)
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 10;
  spec.EA = 7.85e4;
  spec.stretch_damping_ratio = 0.1;
  spec.fixed_balloon = true;
  ChainSim sim(p, spec, 0.1);
  sim.SetLoads(kChainGravityBuoyancy);
  State s;
  s.q[kZ] = -35000;
  sim.SetStraightState(s);
  const int n = spec.segments;
  const double L = p.l / n, k = spec.EA / L;
  double stretch = 0;
  for (int i = 0; i < n; ++i) stretch += (p.m_T / n * p.g_T * (n - i) + p.m_S * p.g_S) / k;
  for (int step = 0; step < 1000; ++step) sim.Step();
  const std::vector<Vec3> r = sim.NodePositions();
  const double weight = p.m_T * p.g_T + p.m_S * p.g_S;
  std::printf("stretch %.6f m, length %.6f m, top tension %.9f N (weight %.9f N)\n", stretch,
              r.back()[2] - r.front()[2], sim.TopTension(), weight);
  // an equilibrium: after 100 s nothing has moved beyond rounding (positions of 3.5e4 m carry
  // 1e-11 m and the tension 1e-16 of its 1e3 N)
  EXPECT_NEAR(r.back()[2] - r.front()[2], p.l + stretch, 1e-6);
  EXPECT_NEAR(sim.TopTension(), weight, 1e-9 * weight);
  EXPECT_GT(stretch, 150.0);  // 1.3% of 15 km: the line's real stretch under its load
}

TEST(ChainSim, StaticShapeMatchesTheContinuousCable) {
  // the static test: the tether with the sail's weight at its end, hanging from a fixed
  // balloon in a uniform horizontal wind, relaxed to equilibrium, against the shooting solution of
  // the continuous cable (cable_equilibrium.h). The drag is that of 25 m/s at 20 km's density
  // (rho U^2 = 0.0889 * 25^2: 500 N over the line, the top bent 13 degrees, the sail 3.5 km
  // downwind), given as 250 m/s at a hundredth of the density: the equilibrium depends on rho U^2
  // only (T1), while the drag's damping of the swing, rho d C_Dn U L^3 / 3, is ten times smaller,
  // so the chain relaxes in 1200 s instead of 10000 (measured: offset settled to 1e-7 by 1200 s)
  const Params& p = PaperParams();
  const double rho = 0.000889;
  const Vec3 wind = {250, 0, 0};
  CableProblem c;
  c.length = p.l;
  c.weight_per_length = p.m_T / p.l * p.g_T;
  c.rho = rho;
  c.d = p.d_T;
  c.C_Dn = p.C_Dn;
  c.C_Dt = p.C_Dt;
  c.wind = wind;
  c.end_load = {0, 0, p.m_S * p.g_S};
  const CableSolution cable = SolveHangingCable(c, 4000);
  double prev_t = 1e300, prev_x = 1e300;
  for (int n : {10, 20, 50}) {
    ChainSpec spec;
    spec.segments = n;
    spec.fixed_balloon = true;
    // a 0.2 s step: the equilibrium does not depend on it, and the fastest transverse mode at
    // N = 50 (2 sqrt(T / (m_seg L_seg)) = 5.4 rad/s) is at 1.1 of RK4's stability limit 2.8
    ChainSim sim(p, spec, 0.2);
    sim.SetAir(std::make_shared<UniformAir>(p, rho, wind));
    sim.SetLoads(kChainGravityBuoyancy | kChainTetherDrag);
    // mass-proportional damping at 0.05 1/s: the 240 s pendulum (0.026 rad/s) critically damped,
    // every faster mode decaying at 0.025 1/s at least; 1200 s leave (1 + 31) e^-31 ~ 1e-12 of
    // the pendulum's start and e^-30 of the others
    sim.SetRelaxationDamping(0.05);
    State s;
    s.q[kZ] = -35000;
    sim.SetStraightState(s);
    for (int k = 0; k < 6000; ++k) sim.Step();
    const std::vector<Vec3> r = sim.NodePositions();
    const double offset = r.back()[0] - r.front()[0];
    const double tension = sim.TopTension();
    const double et = std::fabs(tension / cable.top_tension - 1);
    const double ex = std::fabs(offset / cable.end_offset[0] - 1);
    std::printf(
        "N = %d: top tension %.4f N (cable %.4f, rel err %.2e), sail offset %.3f m (cable "
        "%.3f, rel err %.2e)\n",
        n, tension, cable.top_tension, et, offset, cable.end_offset[0], ex);
    if (n == 50) {
      EXPECT_LT(et, 0.005);  // the bounds at N = 50
      EXPECT_LT(ex, 0.01);
    }
    EXPECT_LT(et, prev_t);  // the error falls as N grows
    EXPECT_LT(ex, prev_x);
    prev_t = et;
    prev_x = ex;
  }
}

}  // namespace
}  // namespace stratosat
