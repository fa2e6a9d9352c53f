// The analytic engine of the segmented tether: the O(N) dynamics of chain_dynamics.h under the
// loads that mujoco/chain_sim.h applies, stepped by the same classical RK4 with the command held
// over the step. It is the analytic reference of the chain (engine-vs-analytic tests compare the
// two) and, being O(N), its fast engine (`stratosat run --engine analytic`, README "Flexible
// tether").
//
// Loads at every stage, at the stage's time and the bodies' current points (paper frame), as
// chain_sim.h states them:
//   balloon  weight m_B g_B, buoyancy -B and drag A_B at r_B (the Air's surroundings with r_T =
//            the chord's midpoint)
//   segment  weight m_seg g_T(r_i) at its centre r_i (N = 1: the surroundings' g_T); with tether
//            drag, the law (T1) of model/tether_drag.h at r_i times the segment's length L + s_i
//   sail     weight m_S g_S and the sail and rudder forces (model/aero.h, psi the sail's heading)
//            at O_S, and their vertical moment about O_S,
//            M_z = x_OA (-A_S1 sin psi + A_S2 cos psi) + x_OR (-A_R1 sin psi + A_R2 cos psi)
//            (lagrange_model.cc (D5): the weight acts on the yaw axis and has none)
#ifndef STRATOSAT_ANALYTIC_ANALYTIC_CHAIN_H_
#define STRATOSAT_ANALYTIC_ANALYTIC_CHAIN_H_

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "analytic/chain_dynamics.h"
#include "control/observation.h"
#include "model/chain_report.h"
#include "model/chain_spec.h"
#include "model/params.h"
#include "model/state.h"
#include "model/surroundings.h"

namespace stratosat {

class AnalyticChain {
 public:
  // timestep [s] > 0, air not null (e.g. env/environment.h's Environment::Paper for Table 1's
  // world). Throws std::invalid_argument for a bad spec, step or air.
  AnalyticChain(const Params& p, const ChainSpec& spec, double timestep,
                std::shared_ptr<const Air> air);
  void SetLoads(unsigned which) { loads_ = which; }  // ChainLoads bits (default: all but drag)
  // as ChainSim::SetStraightState: the tether straight along alpha and beta of s (the relative
  // angles below the first zero), an extensible one at the hanging chain's static stretch
  void SetStraightState(const State& s, double t = 0.0);
  // one RK4 step with the rudder deflection delta [rad] (clamped to +-delta_max) held
  void Step(double delta);
  double time() const { return t0_ + static_cast<double>(steps_) * h_; }
  double Delta() const { return delta_; }  // the deflection of the last step (clamped)

  // at the current state
  PlantKinematics Kinematics();  // what the chord observation (control/observation.h) is made of
  std::vector<Vec3> NodePositions();
  ChainReport Report();  // loads and tension at the current state and the last deflection
  // the report at the first stage of the last Step
  const ChainReport& StepStartReport() const { return step_start_; }
  // mechanical energy in Table 1's constant gravities, grouped as ChainSim::Energy [J]
  double Energy();

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t = 0.0);
  ChainDynamics& dynamics() { return dyn_; }
  const ChainSpec& spec() const { return spec_; }

 private:
  // q'' at (t, q, q') with deflection delta; fills *report when not null
  void Accelerations(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double delta,
                     Eigen::VectorXd* qdd, ChainReport* report);

  Params p_;
  ChainSpec spec_;
  ChainDynamics dyn_;
  std::shared_ptr<const Air> air_;
  unsigned loads_ = kChainGravityBuoyancy | kChainBodyAero | kChainRudder;
  double h_ = 0, t0_ = 0, delta_ = 0;
  long steps_ = 0;
  Eigen::VectorXd q_, qd_;
  ChainReport step_start_;
  // RK4 scratch
  Eigen::VectorXd q0_, v0_, kq_, kv_, qs_, vs_, acc_;
};

}  // namespace stratosat

#endif  // STRATOSAT_ANALYTIC_ANALYTIC_CHAIN_H_
