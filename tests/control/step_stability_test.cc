// The step's stability estimate (src/control/step_stability.h): the held yaw loop's poles against
// the held loop stepped by each integrator, the limits at |z| = 1, the passive modes against their
// measured periods, the estimate against the full closed loop linearized over one step, and a run
// beyond the limit going wrong.
#include "control/step_stability.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "env/geopotential.h"
#include "env/superpressure.h"
#include "env/ussa76.h"
#include "io/scenario.h"
#include "sim/scenario_run.h"
#include "support/scenario_test_support.h"
#include "validation/validation.h"

namespace stratosat {
namespace {

using Z = std::complex<double>;

double Radius(const std::array<Z, 2>& z) { return std::max(std::abs(z[0]), std::abs(z[1])); }

// the one-step map of the held loop with the sail's stiffness a, psi'' = c_k - a (psi - psi_k),
// c_k = -(k_d psi_k' + k_p psi_k), stepped as each integrator steps it: RK4's four stages with c_k
// held, or v += h psi''(t_k), psi += h v (semi-implicit Euler)
Eigen::Matrix2d HeldLoopMap(double k_d, double k_p, double a, double h, StepScheme scheme) {
  Eigen::Matrix2d A;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d x = Eigen::Vector2d::Unit(j);
    const double c = -(k_d * x[1] + k_p * x[0]), psi_k = x[0];
    const auto f = [&](const Eigen::Vector2d& s) {
      return Eigen::Vector2d(s[1], c - a * (s[0] - psi_k));
    };
    if (scheme == StepScheme::kRk4) {
      const Eigen::Vector2d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                            k4 = f(x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    } else {
      x[1] += h * f(x)[1];
      x[0] += h * x[1];
    }
    A.col(j) = x;
  }
  return A;
}

std::vector<Z> Sorted(std::vector<Z> z) {
  std::sort(z.begin(), z.end(), [](Z a, Z b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return z;
}

const struct { double k_d, k_p; } kGains[] = {{4, 4}, {8, 4}, {1, 4}, {3, 0.5}, {0.5, 10}};

// the sail's yaw stiffness in the paper's world (0.806 1/s^2), in USSA76's (8.47), none, and an
// unstable vane (a < 0: an aerodynamic centre ahead of the pivot)
const double kStiffness[] = {0.0, 0.806, 8.47, -0.5};

TEST(StepStability, HeldLoopPolesAreTheEigenvaluesOfTheSteppedLoop) {
  for (StepScheme scheme : {StepScheme::kRk4, StepScheme::kSemiImplicitEuler}) {
    for (const auto& g : kGains) {
      for (double a : kStiffness) {
        for (double h : {0.01, 0.1, 0.25, 0.4, 0.5, 0.7}) {
          const Eigen::EigenSolver<Eigen::Matrix2d> es(HeldLoopMap(g.k_d, g.k_p, a, h, scheme));
          const auto want = Sorted({es.eigenvalues()[0], es.eigenvalues()[1]});
          const auto z = HeldYawLoopPoles(g.k_d, g.k_p, a, h, scheme);
          const auto got = Sorted({z[0], z[1]});
          for (int i = 0; i < 2; ++i) {
            // both are a 2x2 problem's roots in double precision; the closest pair here (k_d^2 =
            // 4 k_p at h = 0.01) is 4e-3 apart, so rounding moves them by ~1e-14
            EXPECT_NEAR(got[i].real(), want[i].real(), 1e-12) << g.k_d << " " << a << " " << h;
            EXPECT_NEAR(got[i].imag(), want[i].imag(), 1e-12) << g.k_d << " " << a << " " << h;
          }
        }
      }
    }
  }
}

TEST(StepStability, LimitIsWhereAPoleReachesTheUnitCircle) {
  // the closed forms of the header for the paper's gains and k_d3 = 8
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(4, 4, 0, StepScheme::kRk4), 0.5);
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(8, 4, 0, StepScheme::kRk4), 0.25);
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(4, 4, 0, StepScheme::kSemiImplicitEuler), std::sqrt(2.0) - 1);
  // k_d^2 < k_p: the complex pair leaves the unit circle first, at h = 2 k_d / k_p
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(1, 4, 0, StepScheme::kRk4), 0.5);
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(0.5, 10, 0, StepScheme::kRk4), 0.1);
  // the stiffness does not enter the semi-implicit Euler (its one stage sees w = 0)
  EXPECT_DOUBLE_EQ(HeldYawLoopLimit(4, 4, 8.47, StepScheme::kSemiImplicitEuler),
                   std::sqrt(2.0) - 1);
  // with it, RK4 follows the exact flow's (2/w) atan(w/k_d): to 3e-4 at w h = 0.44 (the paper's
  // world), to 2% at w h = 1.28 (USSA76's), RK4's polynomials against the flow's (w h)^5/120
  for (const auto& c : {std::pair<double, double>{0.806, 3e-4}, {8.47, 0.025}}) {
    const double w = std::sqrt(c.first);
    const double exact = 2 / w * std::atan(w / 4);
    EXPECT_NEAR(HeldYawLoopLimit(4, 4, c.first, StepScheme::kRk4), exact, c.second * exact);
  }
  for (StepScheme scheme : {StepScheme::kRk4, StepScheme::kSemiImplicitEuler}) {
    for (const auto& g : kGains) {
      for (double a : kStiffness) {
        const double h = HeldYawLoopLimit(g.k_d, g.k_p, a, scheme);
        ASSERT_TRUE(std::isfinite(h)) << g.k_d << " " << a;
        // 1e-6 relative on either side moves |z| by ~1e-6 (|dz/dh| ~ k_d): far above rounding
        EXPECT_LT(Radius(HeldYawLoopPoles(g.k_d, g.k_p, a, h * (1 - 1e-6), scheme)), 1.0);
        EXPECT_GT(Radius(HeldYawLoopPoles(g.k_d, g.k_p, a, h * (1 + 1e-6), scheme)), 1.0);
        // and the radius is below 1 all the way from 0 to the limit (no earlier crossing)
        for (int i = 1; i < 1000; ++i) {
          EXPECT_LT(Radius(HeldYawLoopPoles(g.k_d, g.k_p, a, h * i / 1000.0, scheme)), 1.0);
        }
        // the warning step: the first with a pole of negative real part, below the limit
        const double w = HeldYawLoopWarningStep(g.k_d, g.k_p, a, scheme);
        EXPECT_LE(w, h);
        const auto left = [&](double x) {
          const auto z = HeldYawLoopPoles(g.k_d, g.k_p, a, x, scheme);
          return std::min(z[0].real(), z[1].real()) < 0;
        };
        if (w < h) {
          EXPECT_TRUE(left(w * (1 + 1e-6))) << g.k_d << " " << a;
          for (int i = 1; i < 1000; ++i) EXPECT_FALSE(left(w * i / 1000.0)) << g.k_d << " " << a;
        }
      }
    }
  }
  // the paper's gains: warned from 1 - 1/sqrt(2) = 0.293 s (a = 0: the pole product 1 - 4h + 2h^2
  // changes sign there), 0.59 of the limit
  EXPECT_NEAR(HeldYawLoopWarningStep(4, 4, 0, StepScheme::kRk4), 1 - 1 / std::sqrt(2.0), 1e-11);
  EXPECT_THROW(HeldYawLoopLimit(0, 4, 0, StepScheme::kRk4), std::invalid_argument);
  EXPECT_THROW(HeldYawLoopLimit(4, 4, NAN, StepScheme::kRk4), std::invalid_argument);
}

// the one-step map of x'' = -omega^2 x stepped by the integrator
Eigen::Matrix2d OscillatorMap(double omega, double h, StepScheme scheme) {
  Eigen::Matrix2d A;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d x = Eigen::Vector2d::Unit(j);
    const auto f = [&](const Eigen::Vector2d& s) {
      return Eigen::Vector2d(s[1], -omega * omega * s[0]);
    };
    if (scheme == StepScheme::kRk4) {
      const Eigen::Vector2d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                            k4 = f(x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    } else {
      x[1] += h * f(x)[1];
      x[0] += h * x[1];
    }
    A.col(j) = x;
  }
  return A;
}

TEST(StepStability, OscillationLimitIsTheIntegratorsOnTheImaginaryAxis) {
  for (StepScheme scheme : {StepScheme::kRk4, StepScheme::kSemiImplicitEuler}) {
    const double omega = 0.9;
    const auto eig = [&](double h) {
      return Eigen::EigenSolver<Eigen::Matrix2d>(OscillatorMap(omega, h, scheme)).eigenvalues();
    };
    const double limit = OscillationStepLimit(omega, scheme);
    // RK4 damps below the limit (|R| < 1) and grows above it; the symplectic Euler keeps |z| = 1
    // below its limit (to rounding: 1e-9) and grows above it. 1e-3 relative on either side
    // moves |z| by > 1e-6
    EXPECT_LT(eig(limit * 0.999).cwiseAbs().maxCoeff(), 1.0 + 1e-9);
    EXPECT_GT(eig(limit * 1.001).cwiseAbs().maxCoeff(), 1.0 + 1e-6);
    // the warning step: the poles' real part changes sign there (a complex pair: one real part)
    const double w = OscillationWarningStep(omega, scheme);
    EXPECT_GT(eig(w * 0.999)[0].real(), 0.0);
    EXPECT_LT(eig(w * 1.001)[0].real(), 0.0);
  }
}

// a mode of the list, or null
const StepMode* Find(const std::vector<StepMode>& modes, const std::string& key) {
  for (const StepMode& m : modes) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

TEST(StepStability, PaperScenarioHasTheYawLoopAndThePendulum) {
  const Scenario sc = LoadScenario(PaperScenarioPath());
  const auto modes = ScenarioStepModes(sc, *MakeEnvironment(sc));
  ASSERT_EQ(modes.size(), 2u);
  const StepMode* yaw = Find(modes, "yaw_loop");
  ASSERT_NE(yaw, nullptr);
  // the sail's yaw stiffness at the start (psi = beta_S = 0, delta = 0, V_S = 25 m/s): the linear
  // range's Q_S (|x_OA| S_S C_SC + |x_OR| S_R C_RC) / J_z; the central difference's error is
  // ~(1e-4 rad)^2 of the moment's curvature, far below 1e-6
  const Params& p = sc.params;
  const double Q = 0.5 * p.rho_S * 25.0 * 25.0;
  const double a =
      Q * (std::fabs(p.x_OA) * p.S_S * p.C_SC + std::fabs(p.x_OR) * p.S_R * p.C_RC) / p.J_z;
  EXPECT_NEAR(yaw->a, a, 1e-6 * a);
  EXPECT_NEAR(yaw->a, 0.806, 1e-3);
  EXPECT_DOUBLE_EQ(yaw->limit_s, HeldYawLoopLimit(4, 4, yaw->a, StepScheme::kRk4));
  EXPECT_NEAR(yaw->limit_s, 0.4919, 1e-4);  // below 2/k_d3 = 0.5 s: the stiffness
  EXPECT_DOUBLE_EQ(yaw->rate, 2.0);         // s^2 + 4 s + 4 = (s + 2)^2
  EXPECT_EQ(yaw->period_s, 0.0);
  const StepMode* pendulum = Find(modes, "tether_pendulum");
  ASSERT_NE(pendulum, nullptr);
  // the pendulum period measured on MuJoCo (validation.h; 6.4e-10 from the closed form with a
  // 1e-4 rad swing): the estimate uses the start's gravities, Table 1's here, so the two agree to
  // the measurement's own accuracy (1e-6 leaves room for the crossings' interpolation)
  const PendulumResult measured = PendulumPeriod(sc.params, 1e-4, 2000.0, 0.1);
  EXPECT_NEAR(pendulum->period_s, measured.period_s, 1e-6 * measured.period_s);
  EXPECT_NEAR(pendulum->limit_s, 2 * std::sqrt(2.0) * measured.period_s / (2 * M_PI),
              1e-6 * pendulum->limit_s);
  // no heave (constant buoyancy) and no weathervane (the rudder law holds the yaw)
  EXPECT_EQ(Find(modes, "superpressure_heave"), nullptr);
  EXPECT_EQ(Find(modes, "sail_weathervane"), nullptr);
  // the scenario's own step warns about nothing
  EXPECT_TRUE(StepWarnings(modes, sc.dt).empty());
  EXPECT_EQ(RefusingMode(modes, sc.dt), nullptr);
}

TEST(StepStability, SegmentedTetherHasItsZigzagAndStretchModes) {
  // the segmented scenarios: the tether's fastest transverse mode (and with EA its axial one) join
  // the rigid modes, with the closed forms of step_stability.h; 160 segments at the scenario's
  // 0.1 s step are warned about (the run diverges: README "Flexible tether"), 80 are not
  const std::string base =
      ReadText(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/paper_orbit_change_segments20.toml");
  for (int n : {20, 80, 160}) {
    std::string text = base;
    const std::string key = "\nsegments = 20";
    const auto at = text.find(key);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, key.size(), "\nsegments = " + std::to_string(n) + "\nEA = 7.85e4");
    const std::string rel = "params = \"../models/params.toml\"";
    text.replace(text.find(rel), rel.size(),
                 "params = \"" + std::string(STRATOSAT_MODELS_DIR) + "/params.toml\"");
    const Scenario sc = ParseScenario(text, "segmented.toml", ".");
    const auto modes = ScenarioStepModes(sc, *MakeEnvironment(sc));
    const StepMode* zigzag = Find(modes, "tether_zigzag");
    const StepMode* stretch = Find(modes, "tether_stretch");
    ASSERT_NE(zigzag, nullptr);
    ASSERT_NE(stretch, nullptr);
    const Params& p = sc.params;
    const double L = p.l / n, m = p.m_T / n;
    // the paper's world: Table 1's gravities at the start, so the closed forms to rounding
    EXPECT_NEAR(zigzag->rate, std::sqrt(12 * (p.m_T * p.g_T + p.m_S * p.g_S) / (m * L)),
                1e-12 * zigzag->rate);
    EXPECT_NEAR(stretch->rate, std::sqrt(4 * 7.85e4 / L / m), 1e-12 * stretch->rate);
    EXPECT_DOUBLE_EQ(zigzag->limit_s, OscillationStepLimit(zigzag->rate, StepScheme::kRk4));
    bool warned = false;
    for (const std::string& w : StepWarnings(modes, sc.dt)) {
      warned = warned || w.find("fastest transverse mode") != std::string::npos;
    }
    EXPECT_EQ(warned, n == 160) << n;
    // a passive mode is warned about, never refused (the yaw loop alone is)
    EXPECT_EQ(RefusingMode(modes, sc.dt), nullptr);
  }
}

TEST(StepStability, SailStiffnessScalesWithTheDensityAtTheSail) {
  // USSA76's air at 20 km is ten times denser than Table 1's rho_S: the stiffness, a dynamic
  // pressure times the same geometry, scales with it (the airspeed is 25 m/s in both); 1e-6 for
  // the two central differences
  const Scenario paper = LoadScenario(PaperScenarioPath());
  const Scenario us =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/paper_orbit_change_ussa76.toml");
  const auto env = MakeEnvironment(us);
  const double rho = env->AtState(0.0, us.initial.q).rho_S;
  const auto paper_modes = ScenarioStepModes(paper, *MakeEnvironment(paper));
  const StepMode* a0 = Find(paper_modes, "yaw_loop");
  const auto us_modes = ScenarioStepModes(us, *env);
  const StepMode* a1 = Find(us_modes, "yaw_loop");
  ASSERT_NE(a0, nullptr);
  ASSERT_NE(a1, nullptr);
  EXPECT_NEAR(a1->a / a0->a, rho / paper.params.rho_S, 1e-6 * rho / paper.params.rho_S);
  EXPECT_LT(a1->limit_s, a0->limit_s);  // the stiffer vane lowers the held loop's limit
  std::printf("yaw stiffness %.4f 1/s^2 (paper), %.4f (USSA76): limits %.4f s, %.4f s\n", a0->a,
              a1->a, a0->limit_s, a1->limit_s);
}

TEST(StepStability, SuperpressureHeaveHasItsClosedFormPeriod) {
  const Scenario sc =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/sheared_orbit_change.toml");
  const auto env = MakeEnvironment(sc);
  const auto modes = ScenarioStepModes(sc, *env);
  const StepMode* heave = Find(modes, "superpressure_heave");
  ASSERT_NE(heave, nullptr);
  // the closed form of tests/env/environment_test.cc (its heave period is measured on both
  // engines to 1e-4): k = -dB/dh + sum m_i dg/dh at the bodies, hanging straight down
  const Params& p = sc.params;
  const double h0 = -sc.initial.q[kZ];
  auto dg = [](double h) { return -2 * StandardGravity(h) / (kEarthRadiusUssa76 + h); };
  const double dW = p.m_B * dg(h0) + p.m_T * dg(h0 - p.l / 2) + p.m_S * dg(h0 - p.l);
  const double k = -SuperpressureBuoyancyGradient(env->balloon_volume(), h0) + dW;
  const double T = 2 * M_PI * std::sqrt(p.TotalMass() / k);
  // the estimate's central difference over +-1 m: ~(1 m / 7 km)^2 / 6 ~ 3e-9 relative in k
  EXPECT_NEAR(heave->period_s, T, 1e-7 * T);
  EXPECT_GT(heave->limit_s, 50.0);  // far beyond any accepted step
}

TEST(StepStability, OpenLoopSailWeathervanesAtAboutItsEstimatedPeriod) {
  Scenario sc = LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/open_loop_demo.toml");
  const auto modes = ScenarioStepModes(sc, *MakeEnvironment(sc));
  EXPECT_EQ(Find(modes, "yaw_loop"), nullptr);
  const StepMode* vane = Find(modes, "sail_weathervane");
  ASSERT_NE(vane, nullptr);
  // the sail's yaw in the open-loop run: the time between its first maxima
  sc.dt = 0.01;
  sc.duration = 60;
  ScenarioRun run(sc, "analytic");
  std::vector<double> psi, t, peaks;
  while (!run.done()) {
    const Sample s = run.Step();
    psi.push_back(s.s.q[kPsi]);
    t.push_back(s.t);
  }
  for (size_t i = 1; i + 1 < psi.size(); ++i) {
    if (psi[i] > psi[i - 1] && psi[i] >= psi[i + 1]) peaks.push_back(t[i]);
  }
  ASSERT_GE(peaks.size(), 5u);
  const double measured = (peaks[4] - peaks[0]) / 4;
  std::printf("weathervane: estimate %.3f s, measured %.3f s\n", vane->period_s, measured);
  // the estimate is the isolated yaw row at the start (6.998 s); in the run the sail's force
  // also moves the sail sideways, which turns its airflow and stiffens the vane: the measured
  // swings take 6.3-6.8 s. 12% holds that coupling; a vane stiffness off by a factor (a wrong
  // sign, a missing rudder moment: 20% of it in k, 10% in the period) would not fit
  EXPECT_NEAR(measured, vane->period_s, 0.12 * vane->period_s);
}

// the full closed loop linearized over one step at the scenario's start: the most negative real
// part of the one-step map's eigenvalues (the alternating mode), from one-step runs of perturbed
// initial states (central differences)
double MostNegativePole(Scenario sc, double h, const std::string& engine) {
  sc.dt = h;
  sc.duration = h;
  const auto step = [&](const State& s0) {
    Scenario c = sc;
    c.initial = s0;
    ScenarioRun run(c, engine);
    run.Step();
    return run.state();
  };
  Eigen::Matrix<double, 12, 12> J;
  for (int j = 0; j < 12; ++j) {
    // perturbations ~1e-6 of each coordinate's scale (m, rad, m/s, rad/s): linear, above rounding
    const double e = j < 3 ? 1e-3 : j < 6 ? 1e-7 : j < 9 ? 1e-5 : 1e-9;
    State p = sc.initial, m = sc.initial;
    if (j < 6) {
      p.q[j] += e;
      m.q[j] -= e;
    } else {
      p.qd[j - 6] += e;
      m.qd[j - 6] -= e;
    }
    const State a = step(p), b = step(m);
    for (int k = 0; k < 6; ++k) {
      J(k, j) = (a.q[k] - b.q[k]) / (2 * e);
      J(k + 6, j) = (a.qd[k] - b.qd[k]) / (2 * e);
    }
  }
  const Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(J);
  double most = INFINITY;
  for (int k = 0; k < 12; ++k) most = std::min(most, es.eigenvalues()[k].real());
  return most;
}

TEST(StepStability, EstimateIsAConservativeBoundOfTheFullLoop) {
  const Scenario paper = LoadScenario(PaperScenarioPath());
  const std::string dir = std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/";
  const Scenario us = LoadScenario(dir + "paper_orbit_change_ussa76.toml");
  const Scenario sheared = LoadScenario(dir + "sheared_orbit_change.toml");
  struct Case {
    const Scenario* base;
    double k_d3, k_p3;
    const char* integrator;
    const char* engine;
  } cases[] = {{&paper, 4, 4, "RK4", "analytic"},
               {&paper, 8, 4, "RK4", "analytic"},
               {&paper, 4, 4, "Euler", "mujoco"},
               {&us, 4, 4, "RK4", "analytic"},
               {&sheared, 4, 4, "RK4", "analytic"}};
  for (const Case& c : cases) {
    Scenario sc = *c.base;
    sc.controller.k_d3 = c.k_d3;
    sc.controller.k_p3 = c.k_p3;
    sc.integrator = c.integrator;
    // the modes are kept in a named vector: Find returns a pointer into it
    const std::vector<StepMode> modes = ScenarioStepModes(sc, *MakeEnvironment(sc));
    const StepMode* yaw = Find(modes, "yaw_loop");
    ASSERT_NE(yaw, nullptr);
    const double h = yaw->limit_s;
    const double at = MostNegativePole(sc, h, c.engine);
    const double beyond = MostNegativePole(sc, 1.25 * h, c.engine);
    std::printf(
        "%s, k_d3 = %g, %s: estimate %.4f s; full loop's most negative pole %.4f there, %.4f "
        "at 1.25 times it\n",
        sc.name.c_str(), c.k_d3, c.integrator, h, at, beyond);
    // at the estimate's limit the full loop is still stable (measured -0.53, -0.88, -0.63, -0.87,
    // -0.85: the coupling to the sail's sideways motion adds damping there; the full loop reaches
    // -1 at 0.592, 0.264, 0.474, 0.478 and 0.487 s) and 25% beyond it unstable (measured -1.11 to
    // -1.38): the bound is conservative and within 25% of the full loop's limit
    EXPECT_GT(at, -1.0);
    EXPECT_LT(beyond, -1.0);
  }
}

TEST(StepStability, BeyondTheLimitTheRudderSaturates) {
  // k_d3 = 8 at dt = 0.5 s (twice its limit of 0.249 s; the scenario loader refuses it, a Scenario
  // built in code is run): the alternating command grows until the rudder saturates at
  // delta_max = 30 deg, where at dt = 0.1 s the first 200 s need 0.4 deg after the first second
  Scenario sc = LoadScenario(PaperScenarioPath());
  sc.controller.k_d3 = 8;
  sc.duration = 200;
  const auto peak_after_1s = [&](double dt) {
    Scenario c = sc;
    c.dt = dt;
    ScenarioRun run(c, "analytic");
    double peak = 0;
    while (!run.done()) {
      const Sample s = run.Step();
      if (s.t >= 1.0) peak = std::max(peak, std::fabs(s.delta));
    }
    if (dt > 0.125) {
      EXPECT_FALSE(run.step_warnings().empty()) << dt;  // above half the limit
    }
    return peak * 180 / M_PI;
  };
  const double fine = peak_after_1s(0.1), coarse = peak_after_1s(0.5);
  std::printf("k_d3 = 8: rudder peak after 1 s %.3f deg at dt = 0.1 s, %.3f deg at 0.5 s\n", fine,
              coarse);
  EXPECT_LT(fine, 10.0);            // within the paper's 10 deg operating range; measured 0.40 deg
  EXPECT_NEAR(coarse, 30.0, 1e-9);  // delta_max, clamped exactly
}

TEST(StepStability, WarningsAboveTheWarningStepAndRefusalAtTheLimit) {
  const Scenario sc = LoadScenario(PaperScenarioPath());
  const auto modes = ScenarioStepModes(sc, *MakeEnvironment(sc));
  const StepMode* yaw = Find(modes, "yaw_loop");
  ASSERT_NE(yaw, nullptr);
  EXPECT_NEAR(yaw->warn_s, 0.2855, 1e-4);  // 0.58 of the limit 0.4919 s
  EXPECT_TRUE(StepWarnings(modes, 0.25).empty());
  const auto w = StepWarnings(modes, 0.3);
  ASSERT_EQ(w.size(), 1u);
  for (const char* want : {"simulation.dt = 0.3 s exceeds 0.2855 s", "stability limit 0.4919 s",
                           "the yaw loop", "negative real part", "poles at this step: z = "}) {
    EXPECT_NE(w[0].find(want), std::string::npos) << want << " in " << w[0];
  }
  EXPECT_EQ(RefusingMode(modes, 0.49), nullptr);
  ASSERT_NE(RefusingMode(modes, 0.5), nullptr);
  EXPECT_EQ(RefusingMode(modes, 0.5)->key, "yaw_loop");
  const auto at = StepWarnings(modes, 0.5);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_NE(at[0].find("at or beyond"), std::string::npos) << at[0];
  EXPECT_NE(DescribeStepMode(*yaw).find("stability limit 0.4919 s"), std::string::npos);
}

}  // namespace
}  // namespace stratosat
