// The air and gravity around the three bodies at one instant: what the loads of aero.h and the
// weights and buoyancy of the equations of motion take, instead of Table 1's constants.
//
// Surroundings is a value: the truth (env/environment.h evaluates it from the atmosphere and the
// wind field at the bodies' positions and the time, at every RK4 stage) and the controller's design
// model (its own belief: Table 1, a measurement, or the truth) each hold one.
// PaperSurroundings(p) is Table 1's world, the paper's: rho_B, rho_S, g_B, g_T, g_S, B and the
// winds V35 and V20 toward the east. Every load computed with it is bit for bit the load computed
// before the surroundings existed (a wind's zero y component subtracts exactly).
#ifndef STRATOSAT_MODEL_SURROUNDINGS_H_
#define STRATOSAT_MODEL_SURROUNDINGS_H_

#include <vector>

#include "model/frames.h"
#include "model/params.h"

namespace stratosat {

struct Surroundings {
  double rho_B = 0;  // air density at the balloon [kg/m^3]
  double rho_S = 0;  // air density at the sail [kg/m^3]
  double g_B = 0;    // gravity at the balloon [m/s^2]
  double g_T = 0;    // gravity at the tether's midpoint [m/s^2]
  double g_S = 0;    // gravity at the sail [m/s^2]
  double B = 0;      // buoyancy [N], upward at r_B
  Vec3 wind_B{};     // wind at the balloon, paper frame [m/s]
  Vec3 wind_S{};     // wind at the sail point O_S, paper frame [m/s]

  // total weight m_B g_B + m_T g_T + m_S g_S [N]
  double Weight(const Params& p) const { return p.m_B * g_B + p.m_T * g_T + p.m_S * g_S; }
  // K = (m_T g_T / 2 + m_S g_S) l, the tether pendulum's stiffness [N m] (PAPER_ERRATA.md)
  double PendulumStiffness(const Params& p) const { return (p.m_T * g_T / 2 + p.m_S * g_S) * p.l; }
};

// Table 1's world (the paper's): constant densities and gravities, B, winds V35 and V20 east
inline Surroundings PaperSurroundings(const Params& p) {
  Surroundings s;
  s.rho_B = p.rho_B;
  s.rho_S = p.rho_S;
  s.g_B = p.g_B;
  s.g_T = p.g_T;
  s.g_S = p.g_S;
  s.B = p.B;
  s.wind_B = {p.V35, 0.0, 0.0};
  s.wind_S = {p.V20, 0.0, 0.0};
  return s;
}

// The truth the plant flies in: the surroundings of the bodies and the air along the tether.
// Implemented by env/environment.h; the engines (MuJoCo's callbacks and the analytic plant) take
// one, not owned. Evaluations must be pure functions of their arguments (a turbulent field keeps a
// lazily grown history, but the same (t, point) always gives the same value).
class Air {
 public:
  virtual ~Air() = default;
  // the surroundings at time t [s] of the balloon r_B, the tether's midpoint r_T and the sail
  // point r_S (paper frame [m])
  virtual Surroundings AtBodies(double t, const Vec3& r_B, const Vec3& r_T,
                                const Vec3& r_S) const = 0;
  // air density [kg/m^3] and wind (paper frame [m/s]) at a point r_P of the tether at time t
  virtual double DensityAt(double t, const Vec3& r_P) const = 0;
  virtual Vec3 WindAt(double t, const Vec3& r_P) const = 0;
  // gravity [m/s^2] at a point r_P of the tether at time t: the g_T that AtBodies gives for a
  // tether midpoint there (the default asks AtBodies so; an environment may answer it alone)
  virtual double GravityAt(double t, const Vec3& r_P) const {
    return AtBodies(t, r_P, r_P, r_P).g_T;
  }
  // altitudes [m], strictly ascending, where the density or the wind is not smooth in altitude:
  // the tether's drag quadrature starts a new piece at each (a reference: no copy per stage)
  virtual const std::vector<double>& Kinks() const = 0;
};

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_SURROUNDINGS_H_
