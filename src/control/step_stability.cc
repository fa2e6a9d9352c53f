#include "control/step_stability.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analytic/lagrange_model.h"
#include "io/number_text.h"

namespace stratosat {

namespace {

std::string Pole(std::complex<double> z) {
  if (z.imag() == 0.0) return NumberText(z.real(), 4);
  return NumberText(z.real(), 4) + (z.imag() < 0 ? " - " : " + ") +
         NumberText(std::fabs(z.imag()), 4) + "i";
}

// Surroundings' net upward force on the whole system, B - W [N], with every body moved up by dh
double NetLift(const LagrangeModel& model, const Air& air, const Vec6& q, double dh) {
  Vec6 up = q;
  up[kZ] -= dh;  // z down
  const Surroundings s = model.SurroundingsAt(air, 0.0, up);
  return s.B - s.Weight(model.params());
}

}  // namespace

std::array<std::complex<double>, 2> HeldYawLoopPoles(double k_d, double k_p, double a, double h,
                                                     StepScheme scheme) {
  // the step's coefficients (header): S and C of the free motion, D of the held acceleration
  double S, C, D;
  if (scheme == StepScheme::kRk4) {
    S = h - a * h * h * h / 6;
    C = 1 - a * h * h / 2 + a * a * h * h * h * h / 24;
    D = h * h / 2 - a * h * h * h * h / 24;
  } else {
    S = h;
    C = 1;
    D = h * h;
  }
  // z^2 - tr z + det = 0
  const double tr = 1 + C - k_d * S - k_p * D;
  const double det = C - k_d * S + k_p * (S * S - D * C);
  const double disc = tr * tr - 4 * det;
  if (disc >= 0) {
    // the root of larger magnitude first, the other from the product (no cancellation)
    const double big = (tr + std::copysign(std::sqrt(disc), tr)) / 2;
    const double small = big != 0.0 ? det / big : 0.0;
    return {std::complex<double>(big), std::complex<double>(small)};
  }
  const double im = std::sqrt(-disc) / 2;
  return {std::complex<double>(tr / 2, im), std::complex<double>(tr / 2, -im)};
}

namespace {

void CheckLoop(double k_d, double k_p, double a) {
  if (!(k_d > 0) || !(k_p > 0) || !std::isfinite(k_d) || !std::isfinite(k_p)) {
    throw std::invalid_argument("the yaw loop's gains must be finite and > 0");
  }
  if (!std::isfinite(a)) throw std::invalid_argument("the sail's yaw stiffness must be finite");
}

// the first h > 0 at which crossed(h) holds: marching in steps of scale/1000 (the poles change on
// the scale of the closed form's limit) up to 100 times scale, then bisecting to 1e-12 relative;
// infinite when it never holds there
template <class Crossed>
double FirstStep(double scale, const Crossed& crossed) {
  const double dh = scale / 1000;
  double lo = 0;
  for (int i = 1; i <= 100000; ++i) {
    const double h = i * dh;
    if (crossed(h)) {
      double hi = h;
      while (hi - lo > 1e-12 * hi) {
        const double mid = (lo + hi) / 2;
        (crossed(mid) ? hi : lo) = mid;
      }
      return hi;
    }
    lo = h;
  }
  return INFINITY;
}

}  // namespace

double HeldYawLoopLimit(double k_d, double k_p, double a, StepScheme scheme) {
  CheckLoop(k_d, k_p, a);
  // Euler (which the stiffness does not enter) and a = 0: the closed forms
  if (scheme == StepScheme::kSemiImplicitEuler) return 4 / (k_d + std::sqrt(k_d * k_d + 4 * k_p));
  const double closed = std::fmin(2 / k_d, 2 * k_d / k_p);
  if (a == 0.0) return closed;
  return FirstStep(closed, [&](double h) {
    const auto z = HeldYawLoopPoles(k_d, k_p, a, h, scheme);
    return std::fmax(std::abs(z[0]), std::abs(z[1])) >= 1;
  });
}

double HeldYawLoopWarningStep(double k_d, double k_p, double a, StepScheme scheme) {
  CheckLoop(k_d, k_p, a);
  const double limit = HeldYawLoopLimit(k_d, k_p, a, scheme);
  const double w = FirstStep(std::fmin(2 / k_d, 2 * k_d / k_p), [&](double h) {
    const auto z = HeldYawLoopPoles(k_d, k_p, a, h, scheme);
    return std::fmin(z[0].real(), z[1].real()) < 0;
  });
  return std::fmin(w, limit);
}

double SailYawStiffness(const Params& p, const Surroundings& air, const State& s, double delta) {
  const LagrangeModel model(p);
  const double e = 1e-4;
  Vec6 plus = s.q, minus = s.q;
  plus[kPsi] += e;
  minus[kPsi] -= e;
  return -(model.Acceleration(plus, s.qd, delta, air)[kPsi] -
           model.Acceleration(minus, s.qd, delta, air)[kPsi]) /
         (2 * e);
}

double OscillationStepLimit(double omega, StepScheme scheme) {
  return (scheme == StepScheme::kRk4 ? 2 * std::sqrt(2.0) : 2.0) / omega;
}

double OscillationWarningStep(double omega, StepScheme scheme) {
  return (scheme == StepScheme::kRk4 ? std::sqrt(6 - 2 * std::sqrt(3.0)) : std::sqrt(2.0)) / omega;
}

std::vector<StepMode> StepModes(const StepStabilityInput& in) {
  if (!in.air) throw std::invalid_argument("StepModes: no air");
  const Params& p = in.params;
  std::vector<StepMode> modes;
  const LagrangeModel model(p);
  const Surroundings air0 = model.SurroundingsAt(*in.air, 0.0, in.initial.q);

  // the sail's aerodynamic yaw stiffness at the start: the rudder at 0 in closed loop (its
  // command's own psi-derivative, through b2, is of the order of delta: second order)
  double a = SailYawStiffness(p, air0, in.initial, in.closed_loop ? 0.0 : in.open_loop_delta);
  if (!std::isfinite(a)) a = 0;  // a degenerate start (no finite moment): the closed forms

  if (in.closed_loop) {
    const double k_d = in.controller.k_d3, k_p = in.controller.k_p3;
    StepMode m;
    m.key = "yaw_loop";
    m.k_d = k_d;
    m.k_p = k_p;
    m.a = a;
    m.scheme = in.scheme;
    m.limit_s = HeldYawLoopLimit(k_d, k_p, a, in.scheme);
    m.warn_s = HeldYawLoopWarningStep(k_d, k_p, a, in.scheme);
    const double disc = k_d * k_d - 4 * k_p;  // s^2 + k_d s + k_p = 0
    if (disc >= 0) {
      m.rate = (k_d + std::sqrt(disc)) / 2;
    } else {
      m.rate = std::sqrt(k_p);
      m.period_s = 2 * M_PI / (std::sqrt(-disc) / 2);
    }
    m.name = "the yaw loop of eq. (18) with the rudder command held over a step (k_d3 = " +
             NumberText(k_d, 4) + " 1/s, k_p3 = " + NumberText(k_p, 4) +
             " 1/s^2, the sail's yaw stiffness " + NumberText(a, 4) + " 1/s^2, " +
             (in.scheme == StepScheme::kRk4 ? "RK4" : "semi-implicit Euler") + ")";
    modes.push_back(m);
  }

  const auto oscillation = [&](const char* key, const std::string& what, double omega) {
    if (!(omega > 0) || !std::isfinite(omega)) return;
    StepMode m;
    m.key = key;
    m.rate = omega;
    m.period_s = 2 * M_PI / omega;
    m.limit_s = OscillationStepLimit(omega, in.scheme);
    m.warn_s = OscillationWarningStep(omega, in.scheme);
    m.name = what + " (period " + NumberText(m.period_s, 4) + " s)";
    modes.push_back(m);
  };

  // the tether pendulum with the gravities of the start
  const double I_eff = p.PendulumInertia() - std::pow(p.EndMass() * p.l, 2) / p.TotalMass();
  const double K = air0.PendulumStiffness(p);
  if (I_eff > 0 && K > 0) {
    oscillation("tether_pendulum", "the tether pendulum", std::sqrt(K / I_eff));
  }

  // the heave: k = -d(B - W)/dh by a central difference over +-1 m (the density's scale height is
  // ~7 km: the difference's error ~(1 m / 7 km)^2 / 6 ~ 3e-9 relative)
  const double dh = 1.0;
  const double k =
      -(NetLift(model, *in.air, in.initial.q, dh) - NetLift(model, *in.air, in.initial.q, -dh)) /
      (2 * dh);
  if (k > 0) {
    oscillation("superpressure_heave", "the superpressure heave", std::sqrt(k / p.TotalMass()));
  }

  // a segmented tether's fastest transverse and axial modes (step_stability.h)
  if (in.tether_segments > 0) {
    const double L = p.l / in.tether_segments, m = p.m_T / in.tether_segments;
    const double T = p.m_T * air0.g_T + p.m_S * air0.g_S;
    oscillation("tether_zigzag",
                "the segmented tether's fastest transverse mode (" +
                    std::to_string(in.tether_segments) + " segments)",
                std::sqrt(12.0 * T / (m * L)));
    if (in.tether_EA > 0) {
      oscillation(
          "tether_stretch",
          "the segmented tether's fastest axial mode (EA = " + NumberText(in.tether_EA, 4) + " N)",
          std::sqrt(4.0 * in.tether_EA / L / m));
    }
  }

  if (!in.closed_loop && a > 0) {
    oscillation("sail_weathervane", "the sail's weathervane oscillation with the rudder fixed",
                std::sqrt(a));
  }
  return modes;
}

const StepMode* RefusingMode(const std::vector<StepMode>& modes, double dt) {
  for (const StepMode& m : modes) {
    if (m.key == "yaw_loop" && dt >= m.limit_s) return &m;
  }
  return nullptr;
}

std::string DescribeStepMode(const StepMode& m) {
  return m.name + ": stability limit " + NumberText(m.limit_s, 4) + " s";
}

std::vector<std::string> StepWarnings(const std::vector<StepMode>& modes, double dt) {
  std::vector<std::string> out;
  for (const StepMode& m : modes) {
    if (!(dt > m.warn_s)) continue;
    std::string w = "simulation.dt = " + NumberText(dt, 4) + " s ";
    if (dt >= m.limit_s) {
      w += "is at or beyond the stability limit " + NumberText(m.limit_s, 4) + " s of " + m.name +
           (m.key == "yaw_loop" ? ": the discrete loop is not the continuous one"
                                : ": its integration is unstable");
    } else {
      w += "exceeds " + NumberText(m.warn_s, 4) + " s (" + NumberText(m.warn_s / m.limit_s, 4) +
           " of the stability limit " + NumberText(m.limit_s, 4) + " s) of " + m.name +
           ": a pole of the discrete mode has a negative real part (fewer than 4 steps per period: "
           "it alternates from step to step)";
    }
    if (m.key == "yaw_loop") {
      // the held loop's poles at this step against the continuous design's e^(s dt)
      const auto z = HeldYawLoopPoles(m.k_d, m.k_p, m.a, dt, m.scheme);
      const std::complex<double> root = std::sqrt(std::complex<double>(m.k_d * m.k_d - 4 * m.k_p));
      const std::complex<double> c1 = std::exp((-m.k_d + root) / 2.0 * dt),
                                 c2 = std::exp((-m.k_d - root) / 2.0 * dt);
      w += " (the held loop's poles at this step: z = " + Pole(z[0]) + " and " + Pole(z[1]) +
           "; the continuous loop's e^(s dt): " + Pole(c1) + " and " + Pole(c2) + ")";
    }
    w += "; a step of at most " + NumberText(m.warn_s, 4) + " s is advised";
    out.push_back(w);
  }
  return out;
}

}  // namespace stratosat
