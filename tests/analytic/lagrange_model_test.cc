// Tests of the analytic Lagrange reference model (src/lagrange_model.cc).
//
// Each part of H q'' + n = Q is checked against something computed independently of it:
//   H  against the Hessian of KineticEnergy in q' (and a hand copy of the errata's closed form),
//   n  against d/dt(dL/dq') - dL/dq by finite differences of KineticEnergy and PotentialEnergy,
//   Q  against the virtual work of the aerodynamic forces at their application points,
// and the integrated motion against conservation laws, the pendulum's closed-form period and RK4's
// convergence order. Errors are unit-free: matrix entries by sqrt(H_ii H_jj), vectors of
// generalized forces in the D^(-1/2) norm, D = diag(H), so N and N m components are compared on
// one footing.
#include "analytic/lagrange_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "model/aero.h"
#include "model/params.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kNumRandomStates = 25;
constexpr unsigned kSeed = 20140601;

// a measured error as text for RecordProperty (std::to_string would print 1e-15 as 0.000000)
std::string Sci(double x) {
  std::ostringstream s;
  s.precision(6);
  s << std::scientific << x;
  return s.str();
}

// no aerodynamic forces at all (both densities zero)
Params AeroOff(Params p) {
  p.rho_B = 0.0;
  p.rho_S = 0.0;
  return p;
}

// a random state around the paper's operating point: angles up to 0.5 rad, balloon speeds up to the
// wind speed, tether rates up to twice the pendulum frequency (so Coriolis terms are as large as
// the gravity terms), sail yaw rate up to 1 rad/s
State RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  State s;
  s.q << 5000.0 * unit(rng), 5000.0 * unit(rng), -35000.0 + 500.0 * unit(rng), 0.5 * unit(rng),
      0.5 * unit(rng), 0.5 * unit(rng);
  s.qd << 30.0 * unit(rng), 30.0 * unit(rng), 5.0 * unit(rng), 0.05 * unit(rng), 0.05 * unit(rng),
      1.0 * unit(rng);
  return s;
}

// sqrt(sum_i d_i^power v_i^2): power = -1 is the D^(-1/2) norm of a generalized force,
// power = +1 the D^(1/2) norm of a generalized displacement
double WeightedNorm(const Vec6& v, const Vec6& d, double power) {
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) sum += std::pow(d[i], power) * v[i] * v[i];
  return std::sqrt(sum);
}

// dL/dq' = dT/dq' by central differences in q'. T is exactly quadratic in q', so the central
// difference has no truncation error for any step; steps c_i = sqrt(T_s / H_ii) change T by about
// T_s, which keeps the roundoff at a few eps of the momentum (H_ii only scales the step).
Vec6 MomentumFd(const LagrangeModel& m, const Vec6& q, const Vec6& qd, const Vec6& d, double T_s) {
  Vec6 p;
  for (int i = 0; i < 6; ++i) {
    const double c = std::sqrt(T_s / d[i]);
    Vec6 plus = qd, minus = qd;
    plus[i] += c;
    minus[i] -= c;
    p[i] = (m.KineticEnergy(q, plus) - m.KineticEnergy(q, minus)) / (2.0 * c);
  }
  return p;
}

// steps for central differences in q: T and V are affine or constant in x, y, z (1 m is exact up to
// roundoff); for the angles h = 1e-5 rad ~ eps^(1/3) balances truncation h^2/6 ~ 2e-11 against
// roundoff eps/h ~ 2e-11 (relative)
Vec6 CoordinateSteps() {
  Vec6 h;
  h << 1.0, 1.0, 1.0, 1e-5, 1e-5, 1e-5;
  return h;
}

// gradient of f(q) by central differences
template <typename F>
Vec6 GradientFd(const F& f, const Vec6& q) {
  const Vec6 h = CoordinateSteps();
  Vec6 g;
  for (int j = 0; j < 6; ++j) {
    Vec6 plus = q, minus = q;
    plus[j] += h[j];
    minus[j] -= h[j];
    g[j] = (f(plus) - f(minus)) / (2.0 * h[j]);
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// mass matrix

TEST(LagrangeModelTest, MassMatrixIsHessianOfKineticEnergy) {
  const LagrangeModel model(PaperParams());
  std::mt19937 rng(kSeed);
  double max_err = 0.0;
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    const Mat6 H = model.MassMatrix(s.q);
    const Vec6 d = H.diagonal();
    // steps with energy ~ T_s = max(T, 1 J): see MomentumFd
    const double T_s = std::max(model.KineticEnergy(s.q, s.qd), 1.0);
    Vec6 h;
    for (int i = 0; i < 6; ++i) h[i] = std::sqrt(T_s / d[i]);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        auto T = [&](double si, double sj) {
          Vec6 v = s.qd;
          v[i] += si * h[i];
          v[j] += sj * h[j];
          return model.KineticEnergy(s.q, v);
        };
        const double H_fd = (T(1, 1) - T(1, -1) - T(-1, 1) + T(-1, -1)) / (4.0 * h[i] * h[j]);
        max_err = std::max(max_err, std::abs(H_fd - H(i, j)) / std::sqrt(d[i] * d[j]));
      }
    }
  }
  std::cout << "max |H_fd - H|_ij / sqrt(H_ii H_jj) = " << max_err << "\n";
  RecordProperty("max_normalized_H_error", Sci(max_err));
  // no truncation error (T quadratic in q'); roundoff ~ a few eps * T(q' + h) / T_s (~ eps) per
  // evaluation, divided by the 4 h_i h_j normalisation: 1e-12 (~5000 eps) is a safe bound
  EXPECT_LT(max_err, 1e-12);
}

TEST(LagrangeModelTest, MassMatrixSymmetricPositiveDefinite) {
  const LagrangeModel model(PaperParams());
  std::mt19937 rng(kSeed + 1);
  double min_rel_eig = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    const Mat6 H = model.MassMatrix(s.q);
    // exactly symmetric: the lower triangle is a copy of the upper one
    EXPECT_EQ((H - H.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(H.llt().info(), Eigen::Success);
    // positive definite with margin: eigenvalues of D^(-1/2) H D^(-1/2) (unit-free)
    const Vec6 dinv = H.diagonal().cwiseSqrt().cwiseInverse();
    const Mat6 Hn = dinv.asDiagonal() * H * dinv.asDiagonal();
    const double eig = Eigen::SelfAdjointEigenSolver<Mat6>(Hn).eigenvalues().minCoeff();
    min_rel_eig = std::min(min_rel_eig, eig);
  }
  std::cout << "min eigenvalue of D^-1/2 H D^-1/2 = " << min_rel_eig << "\n";
  RecordProperty("min_normalized_eigenvalue", Sci(min_rel_eig));
  // the tether-balloon coupling (M_e l)^2 / (M_T I_e) = 0.016 leaves the normalised eigenvalues
  // near 1; anything below 0.5 would mean a wrong coupling term
  EXPECT_GT(min_rel_eig, 0.5);
}

// the errata's closed form, typed in again by hand
// (PAPER_ERRATA.md, "Corrected equations of motion")
Mat6 ErrataMassMatrix(const Params& p, const Vec6& q) {
  const double a = q[3], b = q[4];
  const double M_T = p.m_B + p.m_T + p.m_S + p.m_added;
  const double M_e = p.m_T / 2 + p.m_S;
  const double I_e = (p.m_T / 3 + p.m_S) * p.l * p.l;
  const double l = p.l;
  Mat6 H = Mat6::Zero();
  H(0, 0) = H(1, 1) = H(2, 2) = M_T;
  H(0, 3) = H(3, 0) = -M_e * l * std::cos(a) * std::cos(b);
  H(0, 4) = H(4, 0) = M_e * l * std::sin(a) * std::sin(b);
  H(1, 4) = H(4, 1) = M_e * l * std::cos(b);
  H(2, 3) = H(3, 2) = -M_e * l * std::sin(a) * std::cos(b);
  H(2, 4) = H(4, 2) = -M_e * l * std::cos(a) * std::sin(b);
  H(3, 3) = I_e * std::cos(b) * std::cos(b);
  H(4, 4) = I_e;
  H(5, 5) = p.J_z;
  return H;
}

// the errata's n, typed in again by hand
Vec6 ErrataBias(const Params& p, const Vec6& q, const Vec6& qd) {
  const double a = q[3], b = q[4], ad = qd[3], bd = qd[4];
  const double M_e = p.m_T / 2 + p.m_S;
  const double I_e = (p.m_T / 3 + p.m_S) * p.l * p.l;
  const double K = (p.m_T * p.g_T / 2 + p.m_S * p.g_S) * p.l;
  const double l = p.l;
  using std::cos;
  using std::sin;
  Vec6 n;
  n[0] = M_e * l *
         (ad * ad * sin(a) * cos(b) + 2 * ad * bd * cos(a) * sin(b) + bd * bd * sin(a) * cos(b));
  n[1] = -M_e * l * bd * bd * sin(b);
  n[2] =
      -M_e * l *
          (ad * ad * cos(a) * cos(b) - 2 * ad * bd * sin(a) * sin(b) + bd * bd * cos(a) * cos(b)) +
      p.B - p.m_B * p.g_B - p.m_T * p.g_T - p.m_S * p.g_S;
  n[3] = -I_e * ad * bd * sin(2 * b) + K * sin(a) * cos(b);
  n[4] = I_e * ad * ad * sin(b) * cos(b) + K * cos(a) * sin(b);
  n[5] = 0.0;
  return n;
}

TEST(LagrangeModelTest, MatchesErrataClosedForm) {
  Params p = PaperParams();
  p.B = p.Weight() + 500.0;  // B != W so that n3's constant term is exercised
  const LagrangeModel model(p);
  std::mt19937 rng(kSeed + 2);
  double max_H = 0.0, max_n = 0.0;
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    const Mat6 H = model.MassMatrix(s.q);
    const Mat6 H_e = ErrataMassMatrix(p, s.q);
    const Vec6 d = H_e.diagonal();
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        max_H = std::max(max_H, std::abs(H(i, j) - H_e(i, j)) / std::sqrt(d[i] * d[j]));
      }
    }
    const Vec6 n_e = ErrataBias(p, s.q, s.qd);
    // relative to the size of the largest term of n (gravity K, buoyancy excess, Coriolis)
    const double scale = WeightedNorm(n_e, d, -1.0);
    max_n = std::max(max_n, WeightedNorm(model.Bias(s.q, s.qd) - n_e, d, -1.0) / scale);
  }
  std::cout << "model vs errata closed form: max H " << max_H << ", max n " << max_n << "\n";
  RecordProperty("max_H_vs_errata", Sci(max_H));
  RecordProperty("max_n_vs_errata", Sci(max_n));
  // same formulas in a different operation order: a few eps (the n3 difference B - W ~ 500 N of
  // 44 kN loses two digits, hence 100 eps)
  EXPECT_LT(max_H, 10 * kEps);
  EXPECT_LT(max_n, 100 * kEps);
}

// ---------------------------------------------------------------------------------------------
// bias terms

TEST(LagrangeModelTest, BiasMatchesLagrangianFiniteDifferences) {
  Params p = PaperParams();
  p.B = p.Weight() + 500.0;  // B != W so that dV/dz = B - W is exercised
  const LagrangeModel model(p);
  std::mt19937 rng(kSeed + 3);
  double max_cor = 0.0, max_grav = 0.0, max_full = 0.0;
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    const Vec6 d = model.MassMatrix(s.q).diagonal();  // only the norm's weights
    const double T_s = std::max(model.KineticEnergy(s.q, s.qd), 1.0);

    // d/dt (dL/dq') at q'' = 0 is (d^2 L / dq' dq) q': the change of the momentum along q' in q.
    // Step eps_t in time so that the largest angle moves by 1e-5 rad (see CoordinateSteps).
    const double rate = std::max({std::abs(s.qd[kAlpha]), std::abs(s.qd[kBeta]), 1e-12});
    const double eps_t = 1e-5 / rate;
    const Vec6 p_plus = MomentumFd(model, s.q + eps_t * s.qd, s.qd, d, T_s);
    const Vec6 p_minus = MomentumFd(model, s.q - eps_t * s.qd, s.qd, d, T_s);
    const Vec6 dp_dt = (p_plus - p_minus) / (2.0 * eps_t);
    const Vec6 dT_dq = GradientFd([&](const Vec6& q) { return model.KineticEnergy(q, s.qd); }, s.q);
    const Vec6 dV_dq = GradientFd([&](const Vec6& q) { return model.PotentialEnergy(q); }, s.q);

    // n = d/dt(dL/dq') - dL/dq = [dp/dt - dT/dq] + dV/dq: velocity part and gravity/buoyancy part
    const Vec6 n_vel = model.Bias(s.q, s.qd) - model.Bias(s.q, Vec6::Zero());
    const Vec6 n_grav = model.Bias(s.q, Vec6::Zero());
    const Vec6 cor_fd = dp_dt - dT_dq;
    max_cor =
        std::max(max_cor, WeightedNorm(cor_fd - n_vel, d, -1.0) / WeightedNorm(n_vel, d, -1.0));
    max_grav =
        std::max(max_grav, WeightedNorm(dV_dq - n_grav, d, -1.0) / WeightedNorm(n_grav, d, -1.0));
    const Vec6 n = model.Bias(s.q, s.qd);
    max_full =
        std::max(max_full, WeightedNorm(cor_fd + dV_dq - n, d, -1.0) / WeightedNorm(n, d, -1.0));
  }
  std::cout << "n vs d/dt(dL/dq') - dL/dq (D^-1/2 norm, relative): Coriolis/centrifugal " << max_cor
            << ", gravity/buoyancy " << max_grav << ", total " << max_full << "\n";
  RecordProperty("max_rel_coriolis_error", Sci(max_cor));
  RecordProperty("max_rel_gravity_error", Sci(max_grav));
  RecordProperty("max_rel_bias_error", Sci(max_full));
  // central differences with steps ~ eps^(1/3): truncation and roundoff ~ 2e-11 each, the time
  // difference of the (exact-but-rounded) momentum ~ eps/1e-5 ~ 2e-11; 1e-8 leaves a factor ~100
  // while any wrong or missing term (O(1) relative) fails
  EXPECT_LT(max_cor, 1e-8);
  EXPECT_LT(max_grav, 1e-8);
  EXPECT_LT(max_full, 1e-8);
}

// ---------------------------------------------------------------------------------------------
// generalized forces

TEST(LagrangeModelTest, GeneralizedForceIsVirtualWork) {
  Params p = PaperParams();
  // nonzero vertical offsets: they must drop out (forces are horizontal)
  p.z_OA = 0.3;
  p.z_OR = 0.5;
  const LagrangeModel model(p);
  std::mt19937 rng(kSeed + 4);
  std::uniform_real_distribution<double> rudder(-0.3, 0.3);

  // application points as functions of q (balloon, sail aerodynamic centre, rudder centre)
  auto add = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  };
  auto balloon = [](const Vec6& q) { return Vec3{q[0], q[1], q[2]}; };
  auto sail = [&](const Vec6& q) {
    return add(model.SailPoint(q), SailOffset(q[5], p.x_OA, p.z_OA));
  };
  auto rudder_pt = [&](const Vec6& q) {
    return add(model.SailPoint(q), SailOffset(q[5], p.x_OR, p.z_OR));
  };

  // dr/dq_i by the fourth-order central stencil. Positions: r is affine in x, y, z (exact).
  // Angles: h = 1e-2 rad gives truncation h^4/30 ~ 3e-10; roundoff eps |r| / h with |r| ~ 3.5e4 m
  // is ~ 1e-9 of the smallest lever arm |x_OA| = 0.686 m (dr/dpsi), smaller for alpha, beta (l).
  Vec6 h;
  h << 1.0, 1.0, 1.0, 1e-2, 1e-2, 1e-2;
  auto jac = [&](const auto& point, const Vec6& q, int i) {
    auto at = [&](double s) {
      Vec6 qs = q;
      qs[i] += s * h[i];
      return point(qs);
    };
    const Vec3 p2 = at(2), p1 = at(1), m1 = at(-1), m2 = at(-2);
    Vec3 d;
    for (int c = 0; c < 3; ++c) d[c] = (-p2[c] + 8 * p1[c] - 8 * m1[c] + m2[c]) / (12 * h[i]);
    return d;
  };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto norm = [&](const Vec3& a) { return std::sqrt(dot(a, a)); };

  double max_err = 0.0;
  double max_psi_err = 0.0;
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    const double delta = rudder(rng);
    const AeroLoads f = model.Aero(s.q, s.qd, delta);  // forces held fixed
    const Vec6 Q = model.GeneralizedForce(s.q, s.qd, delta);
    for (int i = 0; i < 6; ++i) {
      const Vec3 J_B = jac(balloon, s.q, i), J_A = jac(sail, s.q, i), J_R = jac(rudder_pt, s.q, i);
      const double Q_vw = dot(f.A_B, J_B) + dot(f.A_S, J_A) + dot(f.A_R, J_R);
      // unit-free: relative to the sum of the magnitudes of the three virtual works
      const double scale =
          norm(f.A_B) * norm(J_B) + norm(f.A_S) * norm(J_A) + norm(f.A_R) * norm(J_R);
      const double err = std::abs(Q[i] - Q_vw) / scale;
      max_err = std::max(max_err, err);
      if (i == kPsi) max_psi_err = std::max(max_psi_err, err);
    }
  }
  std::cout << "Q vs virtual work: max relative error " << max_err << " (psi component "
            << max_psi_err << ")\n";
  RecordProperty("max_rel_Q_error", Sci(max_err));
  // stencil truncation 3e-10 and roundoff 1e-9 (see h above): 1e-7 leaves a factor ~100
  EXPECT_LT(max_err, 1e-7);
}

TEST(LagrangeModelTest, SailPointVelocityIsDerivativeOfSailPoint) {
  const LagrangeModel model(PaperParams());
  std::mt19937 rng(kSeed + 5);
  double max_err = 0.0;
  for (int k = 0; k < kNumRandomStates; ++k) {
    const State s = RandomState(rng);
    // r_S(q + t q') differenced in t; the fourth-order stencil with the angle step 1e-2 rad over
    // the fastest rate keeps truncation ~ 3e-10 and roundoff eps |r_S| / (step l) ~ 1e-12
    const double rate = std::max({std::abs(s.qd[kAlpha]), std::abs(s.qd[kBeta]), 1e-12});
    const double t = 1e-2 / rate;
    auto at = [&](double c) { return model.SailPoint(s.q + c * t * s.qd); };
    const Vec3 p2 = at(2), p1 = at(1), m1 = at(-1), m2 = at(-2);
    const Vec3 v = model.SailPointVelocity(s.q, s.qd);
    const double scale =
        std::hypot(std::hypot(s.qd[0], s.qd[1]), s.qd[2]) + model.params().l * rate;
    for (int c = 0; c < 3; ++c) {
      const double v_fd = (-p2[c] + 8 * p1[c] - 8 * m1[c] + m2[c]) / (12 * t);
      max_err = std::max(max_err, std::abs(v_fd - v[c]) / scale);
    }
  }
  std::cout << "r_S' vs d r_S/dt: max relative error " << max_err << "\n";
  // truncation 3e-10 (see above), margin 30
  EXPECT_LT(max_err, 1e-8);
}

// ---------------------------------------------------------------------------------------------
// integrated motion, aero off

// energy T + V of a state
double Energy(const LagrangeModel& m, const State& s) {
  return m.KineticEnergy(s.q, s.qd) + m.PotentialEnergy(s.q);
}

TEST(LagrangeModelTest, EnergyConservedWithAeroOff) {
  const LagrangeModel model(AeroOff(PaperParams()));
  State s;
  s.q << 0.0, 0.0, -35000.0, 0.01, 0.01, 0.0;
  s.qd << 0.0, 0.0, 0.0, 0.0, 0.0, 0.05;  // a yaw rate too: J_z's energy must stay constant as well
  const double E0 = Energy(model, s);
  // energy exchanged by the swing: V(tilted) - V(upright), the scale of the oscillating terms
  State upright = s;
  upright.q[kAlpha] = upright.q[kBeta] = 0.0;
  const double E_swing = model.PotentialEnergy(s.q) - model.PotentialEnergy(upright.q);
  const double dt = 0.1;
  double max_drift = 0.0;
  for (int step = 0; step < 20000; ++step) {  // 2000 s
    s = Rk4Step(model, s, 0.0, dt);
    max_drift = std::max(max_drift, std::abs(Energy(model, s) - E0));
  }
  const double rel_total = max_drift / std::abs(E0);
  const double rel_swing = max_drift / E_swing;
  std::cout << "energy drift over 2000 s: " << max_drift
            << " J; relative to |E0| = " << std::abs(E0) << " J: " << rel_total
            << "; relative to the swing energy " << E_swing << " J: " << rel_swing << "\n";
  RecordProperty("energy_drift_rel_E0", Sci(rel_total));
  RecordProperty("energy_drift_rel_swing", Sci(rel_swing));
  // RK4's energy error per step for an oscillator is ~ (omega dt)^6 / 144 ~ 2e-18
  // (omega = 0.026 rad/s), ~ 5e-14 over 20000 steps, plus roundoff of |E0| ~ 1.5e7 J; 1e-9 is the
  // required bound. It is checked against the swing energy, which is 1e4 times smaller than |E0|
  // (stricter).
  EXPECT_LT(rel_swing, 1e-9);
  EXPECT_LT(rel_total, 1e-9);
}

TEST(LagrangeModelTest, SmallBetaPendulumPeriod) {
  const Params p = AeroOff(PaperParams());
  const LagrangeModel model(p);
  State s;
  s.q << 0.0, 0.0, -35000.0, 0.0, 1e-4, 0.0;
  // closed form: the balloon is free, so y' = -(M_e l / M_T) beta' and
  // I_eff = I_e - (M_e l)^2 / M_T
  const double Mel = p.EndMass() * p.l;
  const double I_eff = p.PendulumInertia() - Mel * Mel / p.TotalMass();
  const double period = 2.0 * M_PI * std::sqrt(I_eff / p.PendulumStiffness());

  // zero crossings of beta with linear interpolation over ~10 periods
  const double dt = 0.1;
  const int steps = static_cast<int>(10.3 * period / dt);
  std::vector<double> crossings;
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    const State next = Rk4Step(model, s, 0.0, dt);
    if ((s.q[kBeta] > 0.0) != (next.q[kBeta] > 0.0)) {
      crossings.push_back(t + dt * s.q[kBeta] / (s.q[kBeta] - next.q[kBeta]));
    }
    s = next;
    t += dt;
  }
  ASSERT_GE(crossings.size(), 20u);
  const double measured = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double rel = std::abs(measured - period) / period;
  std::cout << "pendulum period: closed form " << period << " s, measured " << measured
            << " s over " << (crossings.size() - 1) / 2.0 << " periods, relative error " << rel
            << "\n";
  RecordProperty("pendulum_period_rel_error", Sci(rel));
  // sources: amplitude (nonlinear) correction beta0^2/16 ~ 6e-10,
  // RK4 phase error (omega dt)^4/120 ~ 4e-13,
  // linear interpolation of a crossing ~ (omega dt)^2 dt/period ~ 3e-12; required 1e-6
  EXPECT_LT(rel, 1e-6);
  // the fixed-pivot period 2 pi sqrt(I_e / K) is 0.8% longer: the test tells the two apart
  const double pivot = 2.0 * M_PI * std::sqrt(p.PendulumInertia() / p.PendulumStiffness());
  EXPECT_GT(std::abs(measured - pivot) / period, 1e-3);
}

TEST(LagrangeModelTest, AltitudeConstantAtExactBalance) {
  const Params p = AeroOff(PaperParams());  // B = "balance" in the file: B = Weight()
  ASSERT_EQ(p.B, p.Weight());
  const LagrangeModel model(p);
  const double dt = 0.1;

  // near-upright start (beta = 1e-4): the balloon's altitude stays put
  State s;
  s.q << 0.0, 0.0, -35000.0, 0.0, 1e-4, 0.0;
  double max_dz = 0.0;
  for (int step = 0; step < 20000; ++step) {
    s = Rk4Step(model, s, 0.0, dt);
    max_dz = std::max(max_dz, std::abs(s.q[kZ] + 35000.0));
  }

  // tilted start (0.01, 0.01): z itself swings by (M_e l / M_T) * Delta e_z ~ 22 mm (the sail drops
  // as the tether swings through vertical), but with no net vertical force M_T z + M_e l e_z is
  // constant (z-momentum M_T z' + M_e l e_z' = 0 from rest): that invariant must hold to 1 mm
  State t;
  t.q << 0.0, 0.0, -35000.0, 0.01, 0.01, 0.0;
  const double Mel = p.EndMass() * p.l, M_T = p.TotalMass();
  auto centre = [&](const State& x) { return x.q[kZ] + Mel / M_T * model.TetherDirection(x.q)[2]; };
  const double c0 = centre(t);
  double max_dc = 0.0, max_dz_tilt = 0.0;
  for (int step = 0; step < 20000; ++step) {
    t = Rk4Step(model, t, 0.0, dt);
    max_dc = std::max(max_dc, std::abs(centre(t) - c0));
    max_dz_tilt = std::max(max_dz_tilt, std::abs(t.q[kZ] + 35000.0));
  }
  std::cout << "altitude over 2000 s at B = W: beta0 = 1e-4 start max |dz| = " << max_dz
            << " m; tilted start max |dz| = " << max_dz_tilt
            << " m (physical swing), max drift of z + (M_e l/M_T) e_z = " << max_dc << " m\n";
  RecordProperty("max_dz_small_beta", Sci(max_dz));
  RecordProperty("max_dz_invariant_tilted", Sci(max_dc));
  EXPECT_LT(max_dz, 1e-3);  // required: 1 mm
  EXPECT_LT(max_dc, 1e-3);  // required: 1 mm
  // the tilted swing is bounded by its kinematic amplitude (M_e l / M_T) (1 - cos(0.01)^2) + 1 mm
  EXPECT_LT(max_dz_tilt, Mel / M_T * (1.0 - std::pow(std::cos(0.01), 2)) + 1e-3);
}

// ---------------------------------------------------------------------------------------------
// integrator

TEST(LagrangeModelTest, Rk4IsFourthOrder) {
  const LagrangeModel model(PaperParams());  // aero on: a generic, dissipative, forced trajectory
  // a moderate start (sideslip beta_S = -0.2 rad); the sail's yaw oscillation, about 1.1 rad/s here
  // (no aerodynamic yaw damping), is the fastest motion
  State s0;
  s0.q << 0.0, 0.0, -35000.0, 0.02, -0.03, 0.1;
  s0.qd << 25.0, -2.0, 0.0, 1e-5, -2e-5, 0.01;
  const double delta = 0.05;
  const double t_end = 100.0;
  const Vec6 d = model.MassMatrix(s0.q).diagonal();
  // the trajectory sampled every second
  auto run = [&](double dt) {
    std::vector<State> samples;
    State s = s0;
    const int n = static_cast<int>(std::lround(t_end / dt));
    const int per_second = static_cast<int>(std::lround(1.0 / dt));
    for (int i = 1; i <= n; ++i) {
      s = Rk4Step(model, s, delta, dt);
      if (i % per_second == 0) samples.push_back(s);
    }
    return samples;
  };
  // error: the largest deviation from the reference over the samples, in the D^(1/2) norm
  // (kinetic-energy-like weights, unit-free). The maximum over time is used rather than the final
  // state because a single instant can sit near a sign change of the leading error coefficient.
  auto error = [&](const std::vector<State>& a, const std::vector<State>& ref, bool rates) {
    double e = 0.0;
    for (size_t k = 0; k < ref.size(); ++k) {
      const Vec6 diff = rates ? Vec6(a[k].qd - ref[k].qd) : Vec6(a[k].q - ref[k].q);
      e = std::max(e, WeightedNorm(diff, d, 1.0));
    }
    return e;
  };
  const double dt = 0.1;              // omega dt ~ 0.1: inside RK4's asymptotic range
  const auto ref = run(dt / 2 / 16);  // dt/16 of the finer of the two runs
  const auto coarse = run(dt), fine = run(dt / 2);
  const double e_q1 = error(coarse, ref, false), e_q2 = error(fine, ref, false);
  const double e_v1 = error(coarse, ref, true), e_v2 = error(fine, ref, true);
  std::cout << "RK4 over " << t_end << " s: error ratio e(dt)/e(dt/2) at dt = " << dt << " s: q "
            << e_q1 / e_q2 << ", q' " << e_v1 / e_v2 << " (errors " << e_q1 << ", " << e_q2 << " / "
            << e_v1 << ", " << e_v2 << ")\n";
  RecordProperty("rk4_ratio_q", Sci(e_q1 / e_q2));
  RecordProperty("rk4_ratio_qd", Sci(e_v1 / e_v2));
  // order 4: ratio 2^4 = 16. The band 14..18.5 allows the next-order term (a few % at
  // omega dt ~ 0.1) and the reference's own error ((1/16)^4 of e(dt/2)); order 3 (ratio 8) or
  // order 5 (ratio 32) fails
  EXPECT_GT(e_q1 / e_q2, 14.0);
  EXPECT_LT(e_q1 / e_q2, 18.5);
  EXPECT_GT(e_v1 / e_v2, 14.0);
  EXPECT_LT(e_v1 / e_v2, 18.5);
}

}  // namespace
}  // namespace stratosat
