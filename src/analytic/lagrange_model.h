// Analytic Lagrange reference model of the stratospheric satellite, independent of MuJoCo.
//
// Generalized coordinates (paper frame: x east, y south, z down):
//   q = [x, y, z, alpha, beta, psi]
// x, y, z: balloon tether point r_B [m]; alpha, beta: tether angles [rad], tether unit vector
// e = (-sin(alpha) cos(beta), sin(beta), cos(alpha) cos(beta)); psi: sail yaw about the vertical
// [rad]. Equations of motion H(q) q'' + n(q, q') = Q(q, q', delta), derived by us (see
// lagrange_model.cc) and checked against PAPER_ERRATA.md, "Corrected equations of motion".
#ifndef STRATOSAT_ANALYTIC_LAGRANGE_MODEL_H_
#define STRATOSAT_ANALYTIC_LAGRANGE_MODEL_H_

#include "model/aero.h"
#include "model/params.h"
#include "model/state.h"

namespace stratosat {

class LagrangeModel {
 public:
  explicit LagrangeModel(const Params& p);

  const Params& params() const { return p_; }

  // H(q): 6x6 symmetric positive definite mass matrix (includes m' on x, y, z)
  Mat6 MassMatrix(const Vec6& q) const;
  // n(q, q'): Coriolis/centrifugal terms plus gravity and buoyancy (n3 holds B - sum m g)
  Vec6 Bias(const Vec6& q, const Vec6& qd) const;
  // Q(q, q', delta): generalized aerodynamic forces (balloon drag, sail and rudder)
  Vec6 GeneralizedForce(const Vec6& q, const Vec6& qd, double delta) const;
  // q'' = H^-1 (Q - n)
  Vec6 Acceleration(const Vec6& q, const Vec6& qd, double delta) const;

  // kinetic energy T(q, q') [J]
  double KineticEnergy(const Vec6& q, const Vec6& qd) const;
  // potential energy V(q) of gravity and buoyancy [J] (buoyancy (0, 0, -B) at r_B)
  double PotentialEnergy(const Vec6& q) const;
  // Lagrangian L = T - V [J]
  double Lagrangian(const Vec6& q, const Vec6& qd) const {
    return KineticEnergy(q, qd) - PotentialEnergy(q);
  }

  // kinematics, paper frame
  Vec3 TetherDirection(const Vec6& q) const;                    // e
  Vec3 SailPoint(const Vec6& q) const;                          // r_S = r_B + l e
  Vec3 SailPointVelocity(const Vec6& q, const Vec6& qd) const;  // r_S'
  // aerodynamic loads at this state (ComputeAero with r_B' and r_S')
  AeroLoads Aero(const Vec6& q, const Vec6& qd, double delta) const;

 private:
  Params p_;
};

// one classical fourth-order Runge-Kutta step of length dt [s] with delta held constant
State Rk4Step(const LagrangeModel& model, const State& s, double delta, double dt);

}  // namespace stratosat

#endif  // STRATOSAT_ANALYTIC_LAGRANGE_MODEL_H_
