// A MuJoCo simulation of the stratospheric satellite with a segmented tether (chain_mjcf.h).
//
// It steps with its own classical RK4 over MuJoCo's pipeline stages (the Butcher tableau of
// MuJoCo's mj_RungeKutta, stage times t, t + h/2, t + h/2, t + h), and puts its loads into
// qfrc_applied at every stage, between mj_fwdVelocity and mj_fwdActuation: it does not use the
// process-wide callbacks of force_callbacks.h, so the rigid engine's path is untouched (a rigid
// EngineSim living in the same process passes this data on as foreign, force_callbacks.h).
//
// Loads at every stage, at d->time and the bodies' current points (paper frame, model/):
//   balloon  weight m_B g_B, buoyancy -B and drag A_B at r_B (the Air's surroundings with
//            r_T = the chord's midpoint, which for a straight tether is the rigid rod's centre)
//   segment  weight (m_T / N) g_T(r_i) at its centre r_i, g_T(r_i) the Air's tether gravity at
//            that point; with tether drag, the law (T1) of model/tether_drag.h at r_i: local
//            density and wind there, the segment's own direction and its centre's velocity,
//            times its length (one point per segment)
//   sail     weight m_S g_S at O_S + z_OC, sail and rudder forces of model/aero.h (psi: the sail's
//            heading), as in force_callbacks.cc: their sum at O_S and the vertical part of their
//            moment about O_S (chain_mjcf.h: the sail on its free gimbal stays level)
// The wrenches become generalized forces in O(N): each body's wrench about the tree's reference
// point (MuJoCo's subtree_com of the root), summed over subtrees, dotted with the dofs' cdof.
//
// The controller sees the chord (control/observation.h): Observe(); its policy is called on the
// first stage of a control period with that observation.
#ifndef STRATOSAT_MUJOCO_CHAIN_SIM_H_
#define STRATOSAT_MUJOCO_CHAIN_SIM_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "control/observation.h"
#include "control/rudder_policy.h"
#include "model/aero.h"
#include "model/chain_report.h"
#include "model/params.h"
#include "model/state.h"
#include "model/surroundings.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/mjcf_load.h"

namespace stratosat {

class ChainSim {
 public:
  // Builds the MJCF (chain_mjcf.h) and loads it; timestep [s]. The air is the paper's world
  // (Environment::Paper with the balloon at 35 km) until SetAir. Throws std::invalid_argument.
  ChainSim(const Params& p, const ChainSpec& spec, double timestep);

  void SetAir(std::shared_ptr<const Air> air);
  // the loads applied from now on (ChainLoads bits; default all but the tether's drag)
  void SetLoads(unsigned which) { loads_ = which; }
  // Relaxation to a static equilibrium (tests): a viscous force -c m_b v_b on every segment's and
  // the sail's centre of mass (mass-proportional damping, rate c [1/s]); zero at rest, so it does
  // not move the equilibrium. 0 (the default) for every flight.
  void SetRelaxationDamping(double c) { relax_ = c; }
  void SetPolicy(RudderPolicy* policy, int control_every = 1);
  void SetDelta(double delta);
  double Delta() const;

  // the tether straight along the state's alpha and beta (all relative angles of the segments
  // below the first zero; an extensible tether at the static stretch of the vertical hanging
  // chain), the balloon and the sail as in s
  void SetStraightState(const State& s, double t = 0.0);
  void Step();
  double time() const { return t0_ + static_cast<double>(steps_) * m_->opt.timestep; }

  // at the current state (each evaluates the model there)
  State Observe();                    // chord observation (control/observation.h)
  PlantKinematics Kinematics();       // what Observe is computed from
  std::vector<Vec3> NodePositions();  // r_B, the N - 1 inner nodes, O_S (paper frame) [m]
  Vec3 SailPosition();                // O_S (paper frame) [m]
  double TopTension();                // |force of the tether on the balloon| [N]
  double MaxLevelTilt();              // angle of the sail's vertical axis from the vertical [rad]
  // the report at the first stage of the last Step: its start state, with the command it applied
  const ChainReport& StepStartReport() const { return step_start_; }
  ChainReport Report();
  // mechanical energy at the current state in Table 1's constant gravities (the paper's world):
  // 1/2 v^T M v (M with the balloon's added mass) + the potential of the weights and the buoyancy,
  // grouped about the balloon's height as EngineSim::PotentialEnergy [J]
  double Energy();  // the loads, the sail's position and the top tension, at the current state

  const mjModel* model() const { return m_.get(); }
  mjData* data() { return d_.get(); }
  const ChainSpec& spec() const { return spec_; }

  // generalized force of world-frame force f applied at world point p on body b, added to qfrc
  // the O(N) way (exposed for the test against mj_applyFT; uses the data's current kinematics)
  void AddWrenchForTest(int b, const double f[3], const double p[3], mjtNum* qfrc);

 private:
  struct Wrench {
    double tau[3] = {0, 0, 0};  // moment about the reference point, world frame
    double f[3] = {0, 0, 0};    // force, world frame
  };
  void Eval(double t, bool control_due);  // one pipeline stage at the data's qpos, qvel
  void ApplyLoads(mjtNum* qfrc);
  void AddForce(int b, const double f_W[3], const double p_W[3]);
  void WrenchesToQfrc(mjtNum* qfrc);
  void EvalCurrent();
  PlantKinematics ReadKinematics() const;

  Params p_;
  ChainSpec spec_;
  std::shared_ptr<const Air> air_;
  ModelPtr m_;
  DataPtr d_;
  unsigned loads_ = kChainGravityBuoyancy | kChainBodyAero | kChainRudder;
  double relax_ = 0;
  RudderPolicy* policy_ = nullptr;
  int control_every_ = 1;
  long steps_ = 0;
  double t0_ = 0;
  // indices
  int body_balloon_ = -1, body_gimbal_ = -1, body_sail_ = -1, body_sail_mass_ = -1;
  std::vector<int> body_seg_;
  int dof_balloon_[3] = {-1, -1, -1};
  std::vector<int> qpos_alpha_, qpos_beta_, dof_alpha_, dof_beta_, dof_stretch_;
  int qpos_level_alpha_ = -1, qpos_level_beta_ = -1, qpos_yaw_ = -1, dof_yaw_ = -1;
  int dof_level_alpha_ = -1, dof_level_beta_ = -1;
  int actuator_ = -1;
  // scratch
  std::vector<Wrench> w_;
  Vec3 below_force_W_{};   // external force on everything below the balloon (last ApplyLoads)
  Surroundings last_air_;  // what the last ApplyLoads used
  AeroLoads last_aero_;
  Vec3 last_drag_{};
  ChainReport step_start_;
  ChainReport StageReport();  // from the last Eval: its loads, and the tension from its qacc
  std::vector<mjtNum> q0_, v0_, ka_, kv_;
};

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_CHAIN_SIM_H_
