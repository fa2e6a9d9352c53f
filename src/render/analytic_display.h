// The analytic engines' states drawn in MuJoCo's models, for the video (frame_renderer.h,
// RenderRun): the analytic engines have no mjData, so each state is written into the data of the
// model the MuJoCo engine of the same run is drawn in.
//
// Segmented tether: AnalyticChain (analytic/analytic_chain.h) in the chain's display model
// (chain_display.h). The analytic chain's coordinates are MuJoCo's chain joints (chain_mjcf.h):
//   q = [x, y, z, alpha_0, beta_0, ..., alpha_{N-1}, beta_{N-1}, psi]  ->  balloon_x, balloon_y,
//   balloon_z, seg{i}_alpha, seg{i}_beta (the same relative hinge angles), and psi the sail's
//   heading.
// The MJCF's sail has three hinges more, set as MuJoCo's own sail sits (chain_mjcf.h: started level
// it stays level, with heading psi); the same construction as tests/analytic/chain_dynamics_test.cc
// (CompareWithMujoco):
//   sail_level_alpha, sail_level_beta  undo the last segment's tilt: with u = R^T e_up, the
//       world's up in the last segment's axes (the third row of its xmat), the level hinges'
//       rotation R_x(lb) R_y(-la) (their local axes (1, 0, 0) and (0, -1, 0), chain_mjcf.cc) maps
//       e_up to (-sin la, -sin lb cos la, cos lb cos la) = u, so
//       la = -asin(u_x), lb = atan2(-u_y, u_z)                                            (D1)
//   sail_yaw  psi minus the sail's heading at sail_yaw = 0, the heading of the sail's x axis in
//       the paper frame, atan2(x_P,y, x_P,x) (frames.h)                                   (D2)
// Velocities (the renderer reads only positions, but the data is a whole state): the chain's
// rates as they are; the gimbal's three rates solve
//   omega_last + lb' a_lb + la' a_la + yaw' a_yaw = psi' e_z(paper) = -psi' e_up           (D3)
// (a_j the hinges' world axes; the sail turns only about the vertical at psi'), as in the test.
//
// Rigid rod: the paper's q = [x, y, z, alpha, beta, psi] of the rigid analytic model
// (analytic/analytic_plant.h) in the rigid model, the scenario's MJCF or the generated one
// (mjcf_builder.h), by its joints (mujoco/engine_model.h, WriteJointState: the level hinges at
// beta and alpha, the sail level).
//
// In both, ctrl holds the deflection delta (the rudder actuator's) and time the simulated time.
#ifndef STRATOSAT_RENDER_ANALYTIC_DISPLAY_H_
#define STRATOSAT_RENDER_ANALYTIC_DISPLAY_H_

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "analytic/analytic_chain.h"
#include "model/chain_spec.h"
#include "model/params.h"
#include "model/state.h"
#include "mujoco/engine_model.h"
#include "mujoco/mjcf_load.h"
#include "render/render_run.h"

namespace stratosat {

class AnalyticChainDisplay {
 public:
  // the display model of BuildChainMjcf(p, spec) (ChainDisplayModel) and its data, at q = 0.
  // std::invalid_argument for a fixed balloon (a test set-up, never a run's);
  // std::logic_error when the model lacks a joint of the chain (chain_display.h, chain_mjcf.h).
  AnalyticChainDisplay(const Params& p, const ChainSpec& spec);
  AnalyticChainDisplay(const AnalyticChainDisplay&) = delete;
  AnalyticChainDisplay& operator=(const AnalyticChainDisplay&) = delete;

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

  // the data at the chain's state (q, qd in the coordinates above) at time t [s] with rudder
  // deflection delta [rad]: qpos and qvel by (D1)-(D3), and the data's kinematics (mj_kinematics,
  // mj_comPos, mj_comVel) at that state. std::invalid_argument for q or qd of the wrong size.
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t, double delta);
  void Show(const AnalyticChain& chain) {
    SetState(chain.q(), chain.qd(), chain.time(), chain.Delta());
  }

 private:
  int segments_ = 0;
  int per_segment_ = 2;  // alpha, beta (, s with EA)
  ModelPtr model_;
  DataPtr data_;
  // MuJoCo addresses of the analytic coordinates q[k] (qpos, dof); -1: none (a fixed balloon)
  std::vector<int> qpos_of_, dof_of_;
  int jnt_level_alpha_ = -1, jnt_level_beta_ = -1, jnt_yaw_ = -1;
  int body_last_ = -1, body_sail_ = -1, actuator_ = -1;
};

// RenderRun's source for chain drawn in display (both must outlive the source): time
// chain.time(), advance as given (it steps chain, e.g. through its ScenarioRun) followed by
// display.Show(chain), and the overlay of the current state: t, the chord observation's y and psi
// (control/observation.h: ChordObservation(chain.Kinematics())), y_d(t) (an empty function: no
// desired orbit), delta, the nodes (chain.NodePositions()) and the top tension
// (chain.Report().top_tension). The readings leave the chain's state as it was.
RenderSource AnalyticChainRenderSource(AnalyticChain& chain, AnalyticChainDisplay& display,
                                       std::function<void(double)> advance,
                                       std::function<double(double)> y_d);

class RigidDisplay {
 public:
  // the rigid model: the MJCF at mjcf_path, resolved and checked against p as EngineSim checks it
  // (ResolveModel, CheckMjcfAgainstParams; InputError), or when empty BuildMjcf(p)
  RigidDisplay(const Params& p, const std::string& mjcf_path = "");
  RigidDisplay(const RigidDisplay&) = delete;
  RigidDisplay& operator=(const RigidDisplay&) = delete;

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  // the data at the paper state s at time t [s] with rudder deflection delta [rad], and its
  // kinematics (mj_kinematics)
  void SetState(const State& s, double t, double delta);

 private:
  ModelPtr model_;
  DataPtr data_;
  EngineIndex idx_;
};

// RenderRun's source for a rigid run known by its paper state, drawn in display (which must
// outlive the source): time(), advance(t) as given followed by display.SetState(state(), time(),
// delta()), and the overlay t, y and psi of state(), y_d(t) (empty: none) and delta().
RenderSource PaperStateRenderSource(RigidDisplay& display, std::function<double()> time,
                                    std::function<State()> state, std::function<double()> delta,
                                    std::function<void(double)> advance,
                                    std::function<double(double)> y_d);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_ANALYTIC_DISPLAY_H_
