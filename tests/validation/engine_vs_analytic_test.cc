// MuJoCo (EngineSim) against the analytic Lagrange model (LagrangeModel), through src/validation.h.
//
// First term by term at seeded random states (mass matrix H, bias n, generalized force Q, q''),
// then whole trajectories (open loop, 2000 s), then conservation laws of the engine alone with aero
// off (pendulum period, energy, centre-of-inertia altitude). Two contrast cases show that the
// checks can fail: Table 1's rounded buoyancy makes the centre of inertia climb by the
// hand-computed amount, and a 1 % error in one parameter of the analytic model is caught by the
// mass-matrix comparison. Error measures are validation.h's unit-free norms (D = diag(H)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "analytic/lagrange_model.h"
#include "model/params.h"
#include "mujoco/engine_sim.h"
#include "support/test_params.h"
#include "validation/validation.h"

namespace stratosat {
namespace {

constexpr int kNumStates = 100;  // seeded random states per set (the foundation issue: >= 100)
constexpr unsigned kSeedOperating = 20140601;
constexpr unsigned kSeedWide = 20140602;
constexpr double kDt = 0.1;           // the paper scenario's RK4 step [s]
constexpr double kDuration = 2000.0;  // [s]

// a measured value as text for RecordProperty (std::to_string would print 1e-15 as 0.000000)
std::string Sci(double x) {
  std::ostringstream s;
  s.precision(6);
  s << std::scientific << x;
  return s.str();
}

void Report(const std::string& name, double value) {
  std::cout << "  " << name << " = " << Sci(value) << "\n";
  ::testing::Test::RecordProperty(name, Sci(value));
}

// ---------------------------------------------------------------------------------------------
// term by term at random states

TEST(EngineVsAnalyticTest, PointwiseAtOperatingAngles) {
  const PointwiseErrors e = ComparePointwise(PaperParams(), kNumStates, 0.02, kSeedOperating);
  std::cout << "pointwise, " << kNumStates << " states, |angles| <= 0.02 rad, |delta| <= 0.1:\n";
  Report("mass_matrix_max_rel_err", e.mass_matrix);
  Report("bias_max_rel_err", e.bias);
  Report("generalized_force_max_rel_err", e.generalized_force);
  Report("qacc_max_rel_err", e.qacc);
  // H: a same-state comparison of two exact formulas, so only rounding separates them. MuJoCo's
  // composite-inertia algorithm works with inertias about points up to l = 15 km away: entries of
  // m_S l^2 ~ 2e10 kg m^2 must cancel to leave J_z = 227 kg m^2. With the light yaw body of the
  // builder the cancellation does not reach J_z and the error is a few eps; 1e-10 (~5e5 eps)
  // bounds the rounding of sums of 1e10-sized terms normalised by sqrt(H_ii H_jj).
  EXPECT_LE(e.mass_matrix, 1e-10);
  // n: Coriolis terms from MuJoCo's recursive Newton-Euler at the bodies' centres of mass, gravity
  // and buoyancy subtracted; rounding of terms up to K = 1.5e7 N m against the D^(-1/2) norm of n
  // (which is dominated by the same K): 1e-9 leaves orders of magnitude for rounding while any
  // wrong term (>= 1e-4 relative at these rates) fails
  EXPECT_LE(e.bias, 1e-9);
  // Q and q'': the same force law evaluated on MuJoCo's kinematics (velocity of O_S from a spatial
  // velocity 15 km from the balloon, rounding ~ eps l omega / V_S), and q'' through MuJoCo's
  // constraint solver with the level hinges' soft equality (impedance 0.9999); 1e-8 is the
  // foundation issue's bound, a wrong lever arm or sign is O(1)
  EXPECT_LE(e.generalized_force, 1e-8);
  EXPECT_LE(e.qacc, 1e-8);
}

TEST(EngineVsAnalyticTest, PointwiseAtLargeAngles) {
  const PointwiseErrors e = ComparePointwise(PaperParams(), kNumStates, 0.5, kSeedWide);
  std::cout << "pointwise, " << kNumStates << " states, |angles| <= 0.5 rad, |delta| <= 0.1:\n";
  Report("mass_matrix_max_rel_err", e.mass_matrix);
  Report("bias_max_rel_err", e.bias);
  Report("generalized_force_max_rel_err", e.generalized_force);
  Report("qacc_max_rel_err", e.qacc);
  // H at large tilt: the foundation issue's 1e-8. A yaw body that carried the sail's mass lost J_z
  // to cancellation at 1.1e-8 here (mjcf_builder.h); this bound would catch that design
  EXPECT_LE(e.mass_matrix, 1e-8);
  EXPECT_LE(e.bias, 1e-9);               // as at operating angles
  EXPECT_LE(e.generalized_force, 1e-8);  // as at operating angles
  EXPECT_LE(e.qacc, 1e-8);               // as at operating angles
}

// ---------------------------------------------------------------------------------------------
// trajectories

TEST(EngineVsAnalyticTest, OpenLoopTrajectory) {
  const TrajectoryErrors e = CompareOpenLoop(PaperParams(), TiltedStart(), 0.01, kDuration, kDt);
  std::cout << "open loop " << kDuration << " s, delta = 0.01 rad, tilted start, RK4 dt = " << kDt
            << " s (max over all steps):\n";
  Report("open_loop_max_abs_dx_m", e.max_abs_dx_m);
  Report("open_loop_max_abs_dy_m", e.max_abs_dy_m);
  Report("open_loop_max_abs_dalpha_rad", e.max_abs_dalpha_rad);
  Report("open_loop_max_abs_dbeta_rad", e.max_abs_dbeta_rad);
  Report("open_loop_max_abs_dpsi_rad", e.max_abs_dpsi_rad);
  Report("open_loop_max_constraint_violation_rad", e.max_constraint_violation_rad);
  // Both integrate the same ODE with the same RK4 step, so their truncation errors agree to leading
  // order and the difference is the pointwise error (<= 1e-8 relative, above) carried through 20000
  // steps of a stable, damped system; the bounds are the foundation issue's and grow with the
  // simulated time: 1e-6 m of y (which moves by ~1 km) and 1e-10 rad of beta (which swings ~1e-2)
  EXPECT_LE(e.max_abs_dy_m, 1e-6);
  EXPECT_LE(e.max_abs_dbeta_rad, 1e-10);
  // the level hinges follow the tether angles through a stiff soft constraint started exactly
  // satisfied: its residual stays at rounding level, 1e-12 rad ~ 1e4 eps
  EXPECT_LT(e.max_constraint_violation_rad, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// the engine alone, aero off

TEST(EngineVsAnalyticTest, PendulumPeriodMatchesClosedForm) {
  const PendulumResult r = PendulumPeriod(PaperParams(), 1e-4, kDuration, kDt);
  std::cout << "pendulum (aero off, beta0 = 1e-4 rad, " << kDuration << " s):\n";
  Report("pendulum_period_s", r.period_s);
  Report("pendulum_period_closed_form_s", r.closed_form_s);
  Report("pendulum_period_rel_err", r.rel_err);
  // sources: the amplitude correction beta0^2 / 16 ~ 6e-10, RK4's phase error (omega dt)^4 / 120
  // ~ 4e-13 (omega = 0.026 rad/s), linear interpolation of each crossing ~ 1e-11 of a period;
  // 1e-6 is the foundation issue's bound. A fixed pivot instead of a free balloon is 8e-3 off
  EXPECT_LE(r.rel_err, 1e-6);
  EXPECT_GT(r.period_s, 0.0);
}

TEST(EngineVsAnalyticTest, EnergyAndCentreOfInertiaConserved) {
  const Params p = PaperParams();
  ASSERT_TRUE(p.B_is_balance);
  const ConservationResult r = Conservation(p, kDuration, kDt);
  std::cout << "conservation (aero off, tilted start at rest, " << kDuration << " s, B = W):\n";
  Report("energy_drift_rel", r.energy_drift_rel);
  Report("com_altitude_drift_m", r.com_altitude_drift_m);
  Report("balloon_altitude_excursion_m", r.balloon_altitude_excursion_m);
  // energy relative to the swing energy V0 - V_eq ~ 1.5e3 J: RK4's own drift is ~ (omega dt)^6
  // per step, negligible; the floor is the rounding of the ground-referenced potential
  // |V| ~ B h ~ 1.5e9 J, eps |V| / 1.5e3 J ~ 2e-10 per evaluation. 1e-9 is the foundation issue's
  // bound. Measured: 4.3e-10 after 10 s, 5.3e-10 after 2000 s, the same at dt = 0.05 and 0.2 s:
  // a rounding floor, not integration drift
  EXPECT_LE(r.energy_drift_rel, 1e-9);
  // no net vertical force with the exact balance: the centre of inertia (balloon weighted with
  // m_B + m') cannot move; 1 mm is the foundation issue's bound, rounding of 3.5e4 m is ~1e-11 m
  EXPECT_LE(r.com_altitude_drift_m, 1e-3);
  // the balloon itself moves (the sail rises and falls as the tether swings through vertical):
  // physical, bounded by the kinematic amplitude (M_e l / M_T)(1 - cos(0.01)^2) = 0.0225 m, plus
  // the 1 mm of the invariant
  const double amplitude = p.EndMass() * p.l / p.TotalMass() * (1.0 - std::pow(std::cos(0.01), 2));
  Report("balloon_altitude_kinematic_amplitude_m", amplitude);
  EXPECT_LT(r.balloon_altitude_excursion_m, amplitude + 1e-3);
}

TEST(EngineVsAnalyticTest, RoundedBuoyancyMakesTheCentreOfInertiaClimb) {
  // contrast case: Table 1's rounded B = 44040 N instead of the exact balance 44039.675 N
  Params p = PaperParams();
  p.B = 44040.0;
  p.B_is_balance = false;
  const ConservationResult r = Conservation(p, kDuration, kDt);
  // By hand: the only net external force on the system is F = B - W = 0.325 N upward (aero off; the
  // level-hinge constraints are internal). The z slide carries the whole system, so its equation is
  // the vertical momentum balance d/dt[(m_B + m') z_B' + m_T z_T' + m_S z_S'] = F, i.e. the centre
  // of inertia (weights m_B + m', m_T, m_S; total M_T = 6757.5 kg) accelerates at a = F / M_T and,
  // from rest, climbs h(t) = a t^2 / 2 = 0.325 N / (6757.5 kg) * (2000 s)^2 / 2 = 96.19 m.
  const double F = p.B - p.Weight();
  const double a = F / p.TotalMass();
  const double expected = 0.5 * a * kDuration * kDuration;
  const double rel = std::abs(r.com_altitude_drift_m - expected) / expected;
  std::cout << "contrast, B = 44040 N: B - W = " << F << " N, a = " << a << " m/s^2\n";
  Report("com_altitude_drift_m_B44040", r.com_altitude_drift_m);
  Report("com_altitude_drift_expected_m", expected);
  Report("com_altitude_drift_rel_err", rel);
  EXPECT_NEAR(F, 0.325, 1e-9);  // Table 1 rounding; float error ~ ulp(44040) = 7e-12 N
  // the conservation check above (1 mm) would fail by five orders of magnitude
  EXPECT_GT(r.com_altitude_drift_m, 1.0);
  // within 1 %: the foundation issue's bound for a hand calculation. The motion of the centre of
  // inertia is exactly parabolic and RK4 integrates a constant acceleration exactly, so the
  // measured agreement is far better (rounding only)
  EXPECT_LT(rel, 0.01);
}

// ---------------------------------------------------------------------------------------------
// the comparison can fail

TEST(EngineVsAnalyticTest, MassMatrixComparisonCatchesAOnePercentParameterError) {
  // the engine with Table 1, the analytic model with J_z 1 % too large: the comparison must see it
  // at every state (an inexact MJCF, e.g. a yaw hinge about the tether's axis, shows up the same
  // way: a term of H differs by far more than rounding)
  const Params p = PaperParams();
  Params wrong = p;
  wrong.J_z *= 1.01;
  EngineSim sim(p, kDt);
  const LagrangeModel model(wrong);
  std::mt19937 rng(kSeedWide);
  double min_err = std::numeric_limits<double>::infinity(), max_err = 0.0;
  for (int k = 0; k < kNumStates; ++k) {
    const State s = RandomState(rng, 0.5);
    sim.SetState(s);
    const double e = MassMatrixRelErr(sim.MassMatrix(), model.MassMatrix(s.q));
    min_err = std::min(min_err, e);
    max_err = std::max(max_err, e);
  }
  std::cout << "analytic J_z * 1.01: mass-matrix error over " << kNumStates << " states:\n";
  Report("mass_matrix_rel_err_min_wrong_Jz", min_err);
  Report("mass_matrix_rel_err_max_wrong_Jz", max_err);
  // expected |dH_66| / H_66 = 0.01 / 1.01 = 9.9e-3 at every state; 1e-3 is 1e7 times the
  // comparison's own error (above) and 10 times below the injected error
  EXPECT_GT(min_err, 1e-3);
  EXPECT_NEAR(min_err, 0.01 / 1.01, 1e-6);  // the H_66 entry alone: J_z / (1.01 J_z) - rounding
}

}  // namespace
}  // namespace stratosat
