// Stepping a scenario: the engine (MuJoCo or the analytic model) with its rudder policy, one step
// at a time, each step's sample, and the health checks that stop a failing run with what happened
// and the last state that can be trusted (run_failure.h).
#ifndef STRATOSAT_SIM_SCENARIO_RUN_H_
#define STRATOSAT_SIM_SCENARIO_RUN_H_

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analytic/analytic_chain.h"
#include "analytic/analytic_plant.h"
#include "analytic/lagrange_model.h"
#include "control/controller_error.h"
#include "control/hierarchical_controller.h"
#include "control/step_stability.h"
#include "env/environment.h"
#include "geo/moving_frame.h"
#include "io/scenario.h"
#include "model/aero.h"
#include "mujoco/chain_sim.h"
#include "mujoco/engine_sim.h"
#include "sim/environment_guard.h"
#include "sim/run_failure.h"
#include "sim/sample.h"

namespace stratosat {

class ScenarioRun {
 public:
  // engine: "mujoco" or "analytic" (overrides the scenario's choice when not empty). Throws
  // InputError for an unknown engine, a duration that is not a whole number of steps, or an
  // initial state the environment refuses (the scenario loader checks that before).
  explicit ScenarioRun(const Scenario& sc, const std::string& engine = "");
  ScenarioRun(const ScenarioRun&) = delete;  // the engine holds a pointer to recorder_
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  // one time step; returns the sample at the step's start time (state before the step). A failing
  // step is not counted and throws SimulationFailure (run_failure.h) holding the state before it
  // and that state's sample:
  //  * DivergenceError when MuJoCo warns (the warning in words), the new state is not finite, or it
  //    leaves the model's bounds (status "diverged");
  //  * status "controller_failed" when the controller cannot compute a command (ControllerError);
  //  * status "outside_environment" when the environment refuses a lookup of the step (a gridded
  //    file's times or area left, the standard atmosphere's or the turbulence's range:
  //    environment_guard.h), at the lookup's time; a refused lookup at a non-finite point is a
  //    DivergenceError (the step blew up).
  Sample Step();
  // the sample at the current time, calling the rudder policy once more (for the last row); throws
  // SimulationFailure when the controller fails there or the environment refuses the state
  Sample FinalSample();
  bool done() const { return step_ >= n_steps_; }
  long steps_taken() const { return step_; }  // completed steps
  long total_steps() const { return n_steps_; }
  double time() const;  // steps_taken() dt [s]
  State state() const;
  const Scenario& scenario() const { return sc_; }
  const std::string& engine_name() const { return engine_; }
  EngineSim* engine() { return sim_.get(); }  // null for the analytic model
  ChainSim* chain() { return chain_.get(); }  // the segmented tether's MuJoCo engine (else null)
  AnalyticChain* analytic_chain() { return achain_.get(); }  // its analytic engine (else null)
  bool segmented() const { return chain_ || achain_; }
  // a segmented tether's nodes at the current state, r_B .. O_S (paper frame) [m]
  std::vector<Vec3> ChainNodes();
  const HierarchicalController* controller() const { return ctrl_; }
  // the truth the run flies in, and the analytic plant in it (the analytic engine; the samples'
  // loads for both engines)
  const Environment& environment() const { return *env_; }
  const AnalyticPlant& plant() const { return plant_; }
  // a mission's moving frame (geo/moving_frame.h): the balloon on WGS84 at the current time, moved
  // at the end of every step (null when the scenario is not a mission). A step that ends beyond
  // +-89 deg of latitude fails with status "outside_environment".
  const MovingFrame* frame() const { return frame_.get(); }
  // the run's fast modes and their step limits (control/step_stability.h), and the warnings for
  // its dt: one per mode whose warning step (StepMode::warn_s) dt exceeds. A Scenario built in
  // code is not refused for a step beyond a limit (the scenario loader refuses one): studies of an
  // unstable step (sim/step_convergence.h) run it and are warned.
  const std::vector<StepMode>& step_modes() const { return step_modes_; }
  const std::vector<std::string>& step_warnings() const { return step_warnings_; }

 private:
  // the policy as the engine sees it: remembers the last command, which MuJoCo's reset after a bad
  // number erases from mjData::ctrl
  class Recorder : public RudderPolicy {
   public:
    RudderPolicy* inner = nullptr;
    double last = NAN;
    double Update(double t, const State& s) override {
      last = NAN;
      last = inner->Update(t, s);
      return last;
    }
  };

  Sample Fill(double t, const State& s, double delta) const;
  // what Fill and FillOrWithoutAir share: the time, state, command, the controller's references
  // and a mission's position (no air, no loads)
  Sample StateSample(double t, const State& s, double delta) const;
  // Fill, or when the environment refuses the state, the sample without its air: the state, the
  // command and the references, the air, the loads and the tether's drag NaN
  Sample FillOrWithoutAir(double t, const State& s, double delta) const;
  // throws the failure of a lookup the environment refused, in the step from (t, s) (or at the
  // sample of (t, s)) with the command delta
  [[noreturn]] void OutsideEnvironment(const OutsideEnvironmentError& e, double t, const State& s,
                                       double delta) const;
  // throws the failure of a step from (t0, s0) with sample `row` when the new state is unhealthy
  void CheckHealth(double t0, const State& s0, const Sample& row) const;
  // throws the failure of the controller's update at (t, s)
  [[noreturn]] void ControllerFailed(const ControllerError& e, double t, const State& s) const;
  double AppliedDelta() const;  // the deflection of the last command, as the engine applies it

  // the latitude [deg] of the target y_d of a mission (the last one cached: it changes only during
  // a change of target)
  double TargetLatitude(double y_d) const;

  Scenario sc_;
  std::string engine_;
  std::shared_ptr<MovingFrame> frame_;  // before env_, whose gridded wind reads it
  mutable double cached_y_d_ = NAN, cached_target_deg_ = NAN;
  std::shared_ptr<Environment> env_;             // before the controller, the engine and the plant
  std::shared_ptr<const EnvironmentGuard> air_;  // env_ as the engines, plant and controller see it
  std::unique_ptr<RudderPolicy> policy_;
  HierarchicalController* ctrl_ = nullptr;  // policy_ when closed loop
  Recorder recorder_;                       // wraps policy_
  std::unique_ptr<EngineSim> sim_;
  std::unique_ptr<ChainSim> chain_;        // instead of sim_ when tether.model = "segments"
  std::unique_ptr<AnalyticChain> achain_;  // instead of chain_ with engine "analytic"
  AnalyticPlant plant_;  // the analytic engine, and the kinematics and loads of the samples
  State analytic_state_;
  long step_ = 0, n_steps_ = 0;
  std::vector<StepMode> step_modes_;
  std::vector<std::string> step_warnings_;
};

}  // namespace stratosat

#endif  // STRATOSAT_SIM_SCENARIO_RUN_H_
