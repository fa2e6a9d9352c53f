// How large a time step the closed loop and the structure can take: the stability limit of each
// fast mode of a run, the step at which its discrete-time pole reaches |z| = 1.
//
// The modes (each with its limit h*; the run's step is dt = h):
//
//  * yaw_loop (closed loop only): eq. (18) of Xu & Huo (2014), psi_e'' + k_d3 psi_e' + k_p3 psi_e
//    = 0, is what the rudder law (17) gives when it acts continuously. Here the controller updates
//    once per step and its command is held over the step (zero-order hold). The law cancels the
//    aerodynamic moment N2 and adds the PD terms at the step's start t_k; over the step N2 changes
//    with the yaw, by the sail's aerodynamic yaw stiffness a = (1/J_z) dN2/dpsi (the sail's and
//    the rudder's moments, Q_S (x_OA S_S C_SC + x_OR S_R C_RC) / J_z in the linear range: 0.81
//    1/s^2 in the paper's world, 8.5 in USSA76's ten times denser air at 20 km). With psi_d'' and
//    b2 taken as constant over one step and w = psi_e - psi_e(t_k) (our derivation):
//        w'' = -a w + c_k,   c_k = -(k_d psi_e'(t_k) + k_p psi_e(t_k)),   w(t_k) = 0.
//    The integrator steps this linear system exactly as it steps the plant. With F = [[0, 1],
//    [-a, 0]] (F^2 = -a I), RK4's update of x' = F x + g (g held) is R(hF) x + h Phi(hF) g
//    with its polynomials R = I + Z + Z^2/2 + Z^3/6 + Z^4/24, Phi = I + Z/2 + Z^2/6 + Z^3/24, i.e.
//        S = h - a h^3/6,  C = 1 - a h^2/2 + a^2 h^4/24,  D = h^2/2 - a h^4/24,
//    and with x = (psi_e, psi_e') at the steps
//        x_{k+1} = [[1 - k_p D, S - k_d D], [-k_p S, C - k_d S]] x_k
//    (a = 0: S = h, C = 1, D = h^2/2, which RK4 integrates exactly). MuJoCo's "Euler" is
//    semi-implicit (v += h w'', then w += h v) and evaluates w'' once, at w = 0, where the
//    stiffness does not act: S = h, C = 1, D = h^2 for every a. The poles are the roots of
//        z^2 - (1 + C - k_d S - k_p D) z + det = 0,   det = C - k_d S + k_p (S^2 - D C).
//    With a = 0 Jury's conditions give closed forms: RK4: p(1) = k_p h^2 > 0 always; p(-1) =
//    4 - 2 k_d h > 0, i.e. h < 2/k_d (a real pole leaves through z = -1: the command alternates in
//    sign from step to step); det = 1 - k_d h + k_p h^2/2 < 1, i.e. h < 2 k_d/k_p (a complex pair
//    leaves the unit circle; binding only when k_d^2 < k_p): h* = min(2/k_d, 2 k_d/k_p), 0.5 s for
//    the paper's gains (k_d3 = k_p3 = 4), the limit issue 13 measured, 0.25 s for k_d3 = 8.
//    Euler: p(-1) = 4 - 2 k_d h - k_p h^2 gives h* = 4 / (k_d + sqrt(k_d^2 + 4 k_p)) (0.414 s).
//    The stiffness lowers RK4's limit: for the exact flow (S = sin(wh)/w, C = cos(wh), D =
//    (1 - C)/a, w = sqrt(a)) p(-1) = 2 (1 + C) - 2 k_d S = 0 at h* = (2/w) atan(w/k_d), which RK4's
//    polynomials follow to (wh)^5/120. h* is found numerically (the first h where the larger
//    |z| reaches 1): 0.492 s for the paper's gains in the paper's world, 0.441 s in USSA76's (the
//    exact flow's: 0.432 s).
//    The continuous mode's rate is the largest |s| of s^2 + k_d s + k_p = 0 (2 1/s for the paper's
//    gains, a double root: no oscillation).
//    How good the model is: the full closed loop (controller, plant, the tether's and the sail's
//    lateral motion), linearized over one step at the start, reaches z = -1 at 0.592 s in the
//    paper scenario (k_d3 = 8: 0.264 s; MuJoCo's Euler: 0.474 s), at 0.478 s in the USSA76 one and
//    at 0.487 s in the sheared one: the yaw loop also couples to the sail's sideways motion through
//    the airflow angle, which adds damping at the step's Nyquist frequency. The model's limit is
//    6-17% below the full loop's in each: a conservative bound (tests/control/step_stability_test.cc
//    measures both). Without the stiffness it would not be: 2/k_d3 = 0.5 s is above the USSA76
//    scenario's 0.478 s, and a run of it at dt = 0.5 s diverges (README, "Choosing the time step").
//  * tether_pendulum: the tether and sail swinging about the balloon, omega = sqrt(K / I_eff),
//    K = (m_T g_T / 2 + m_S g_S) l, I_eff = I_e - (M_e l)^2 / M_T (PAPER_ERRATA.md; the closed form
//    of validation.h, period 240 s with Table 1), with the gravities of the air at the start.
//  * superpressure_heave (when the net lift falls with altitude, k > 0: a superpressure balloon,
//    env/superpressure.h): all bodies moving up together, M_T h'' = -k h, k = -d(B - W)/dh,
//    omega = sqrt(k / M_T) (tests/env/environment_test.cc, the heave period).
//  * sail_weathervane (open loop only, when a > 0): the sail's yaw with the rudder fixed, psi'' =
//    -a psi, omega = sqrt(a), a at the start with the fixed rudder (in closed loop the rudder law
//    replaces it). The isolated yaw row: in a run the sail's force also moves the sail sideways,
//    which turns its airflow; the open-loop demo's swings take 6.3-6.8 s against its 7.0 s.
//  * tether_zigzag (a segmented tether, mujoco/chain_mjcf.h): its fastest transverse mode, the
//    neighbouring segments turning opposite ways about their centres. A thin rod of mass m = m_T/N
//    and length L = l/N between two nodes has the kinetic energy m/6 (|v_a|^2 + v_a . v_b +
//    |v_b|^2) (analytic/chain_dynamics.h): with the nodes' lateral motions alternating in sign,
//    v_b = -v_a, every node carries m/3 per rod minus 2 m/6, i.e. m/3, against the stiffness of
//    the tension T on both rods, 2 T / L each side: omega^2 = 4 T / (L m/3) = 12 T / (m L), at
//    most with the top's tension T = m_T g_T + m_S g_S (our derivation; the chain's lateral
//    eigenfrequencies of chain_sim_test's linearization stay below it: tests/mujoco/
//    chain_sim_test.cc: 0.92-0.97 of it). 20 segments: 3.9 rad/s, 80: 15.8 rad/s (limit 0.18 s),
//    160: 31.6 rad/s (0.089 s).
//  * tether_stretch (a segmented tether with EA): the segments' masses on their axial springs
//    k = EA / L moving opposite ways, omega^2 = 4 k / m at most (our derivation, as above).
//  The passive modes are integrated, not held: their limit is the integrator's on the
//  imaginary axis, omega h* = 2 sqrt(2) for RK4 (|R(i y)|^2 = 1 - y^6/72 + y^8/576 = 1 at y^2 = 8)
//  and omega h* = 2 for the semi-implicit Euler (the trace of its update, 2 - omega^2 h^2, reaches
//  -2). With the paper's parameters the pendulum's and the heave's limits are ~100 s and the
//  weathervane's 3.2 s, beyond the largest accepted step (0.5 s); they are stated for completeness
//  and for other parameter sets.
//
// The warning: a run is warned about (stderr, summary.json "step_warnings") when its dt exceeds a
// mode's warning step h_w < h*, the first step at which a pole of the discrete mode reaches the
// left half-plane, Re z < 0: the mode then turns by more than a quarter period per step (fewer
// than 4 steps per period) and the command, or the motion, alternates from step to step, which
// the continuous mode never does. As a fraction of the limit: for the held yaw loop h_w / h* =
// 0.51-0.59 (k_d3 = 4 and 8, a = 0 to 8.5 1/s^2; with a = 0 and any gains the pole product at h =
// h*/2 = 1/k_d is k_p/(2 k_d^2) > 0); for an oscillation, RK4's Re R(i y) = 1 - y^2/2 + y^4/24 = 0
// at y^2 = 6 - 2 sqrt(3), h_w / h* = 0.563, and the semi-implicit Euler's trace 2 - y^2 = 0 at
// y = sqrt(2), h_w / h* = 0.707. A scenario file is refused (InputError) when its dt is at or
// beyond the yaw loop's limit (RefusingMode; io/scenario.cc).
#ifndef STRATOSAT_CONTROL_STEP_STABILITY_H_
#define STRATOSAT_CONTROL_STEP_STABILITY_H_

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "control/controller_config.h"
#include "model/params.h"
#include "model/state.h"
#include "model/surroundings.h"

namespace stratosat {

// how a step integrates: RK4 (both engines) or MuJoCo's semi-implicit Euler
enum class StepScheme { kRk4, kSemiImplicitEuler };

struct StepMode {
  std::string key;      // "yaw_loop", "tether_pendulum", "superpressure_heave", "sail_weathervane",
                        // "tether_zigzag", "tether_stretch"
  std::string name;     // in words, for messages
  double rate = 0;      // [1/s] the continuous mode's fastest |s| (omega for an oscillation)
  double period_s = 0;  // [s] 2 pi / (its imaginary part); 0 when it does not oscillate
  double limit_s = 0;   // [s] the step at which the discrete mode reaches |z| = 1
  double warn_s = 0;    // [s] the step at which a pole of it reaches Re z < 0 (above)
  // yaw_loop: its gains, the sail's aerodynamic yaw stiffness a [1/s^2] and the scheme, for its
  // poles at a given step (HeldYawLoopPoles)
  double k_d = 0, k_p = 0, a = 0;
  StepScheme scheme = StepScheme::kRk4;
};

// the two poles of the held PD loop above at step h [s] (gains k_d > 0 [1/s], k_p > 0 [1/s^2],
// the sail's aerodynamic yaw stiffness a [1/s^2], finite; 0 for the closed forms)
std::array<std::complex<double>, 2> HeldYawLoopPoles(double k_d, double k_p, double a, double h,
                                                     StepScheme scheme);
// its stability limit h* [s]: the first step at which the larger |z| reaches 1 (the closed forms
// for a = 0; to 1e-12 relative otherwise); infinite when none up to 100 times 2/k_d. Throws
// std::invalid_argument for gains that are not > 0 or an a that is not finite
double HeldYawLoopLimit(double k_d, double k_p, double a, StepScheme scheme);
// the sail's aerodynamic yaw stiffness a = -d psi''/d psi [1/s^2] of the model p at state s in
// the surroundings air with the rudder at delta (a central difference over +-1e-4 rad: the moments
// are smooth in psi on the scale of the airflow angle, ~0.1 rad)
double SailYawStiffness(const Params& p, const Surroundings& air, const State& s, double delta);
// its warning step h_w [s]: the first step at which a pole has Re z < 0, found like the limit
// (to 1e-12 relative), at most the limit; arguments as HeldYawLoopLimit
double HeldYawLoopWarningStep(double k_d, double k_p, double a, StepScheme scheme);
// the limit h* of an undamped oscillation of omega [1/s] integrated by the scheme [s]
double OscillationStepLimit(double omega, StepScheme scheme);
// its warning step h_w [s] (above)
double OscillationWarningStep(double omega, StepScheme scheme);

// what the estimate needs of a run: its parameters, the truth at the start, its controller
struct StepStabilityInput {
  Params params;
  const Air* air = nullptr;  // the truth (t = 0 is used); not owned, not null
  State initial;
  bool closed_loop = true;
  ControllerConfig controller;  // closed loop: its gains k_d3, k_p3
  double open_loop_delta = 0;   // open loop: the fixed rudder deflection [rad]
  StepScheme scheme = StepScheme::kRk4;
  int tether_segments = 0;  // a segmented tether's N (0: the rigid rod)
  double tether_EA = 0;     // its axial stiffness [N] (0: inextensible)
};

// the modes above that the run has (each with a limit > 0; infinite when none was found)
std::vector<StepMode> StepModes(const StepStabilityInput& in);

// the mode a step dt [s] is refused for: the held yaw loop when dt is at or beyond its limit. Its
// instability gives a result that looks like one (an alternating or saturated rudder, a run that
// completes); a passive mode integrated beyond its limit blows up and the run reports the
// divergence (exit 3), so it is warned about only. Null when none
const StepMode* RefusingMode(const std::vector<StepMode>& modes, double dt);

// one sentence per mode whose warning step dt exceeds (empty when none)
std::vector<std::string> StepWarnings(const std::vector<StepMode>& modes, double dt);

// "the yaw loop (eq. (18), ...): limit 0.5 s (k_d3 = 4 1/s, ...)": a mode in words with its limit
std::string DescribeStepMode(const StepMode& m);

}  // namespace stratosat

#endif  // STRATOSAT_CONTROL_STEP_STABILITY_H_
