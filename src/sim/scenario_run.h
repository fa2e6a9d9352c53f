// Stepping a scenario: the engine (MuJoCo or the analytic model) with its rudder policy, one step
// at a time, each step's sample, and divergence detection.
#ifndef STRATOSAT_SIM_SCENARIO_RUN_H_
#define STRATOSAT_SIM_SCENARIO_RUN_H_

#include <memory>
#include <stdexcept>
#include <string>

#include "analytic/lagrange_model.h"
#include "control/hierarchical_controller.h"
#include "io/scenario.h"
#include "model/aero.h"
#include "mujoco/engine_sim.h"
#include "sim/sample.h"

namespace stratosat {

// a diverging simulation: the simulated time and the offending quantity
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(double t, const std::string& what)
      : std::runtime_error("diverged at t = " + std::to_string(t) + " s: " + what), time(t) {}
  double time;
};

class ScenarioRun {
 public:
  // engine: "mujoco" or "analytic" (overrides the scenario's choice when not empty)
  explicit ScenarioRun(const Scenario& sc, const std::string& engine = "");

  // one time step; returns the sample at the step's start time (state before the step). Throws
  // DivergenceError when the new state is not finite, MuJoCo warns, or it leaves physical bounds.
  Sample Step();
  // the sample at the current time, calling the rudder policy once more (for the last row)
  Sample FinalSample();
  bool done() const { return step_ >= n_steps_; }
  long steps_taken() const { return step_; }
  long total_steps() const { return n_steps_; }
  double time() const;
  State state() const;
  const Scenario& scenario() const { return sc_; }
  const std::string& engine_name() const { return engine_; }
  EngineSim* engine() { return sim_.get(); }  // null for the analytic model
  const HierarchicalController* controller() const { return ctrl_; }

 private:
  Sample Fill(double t, const State& s, double delta) const;
  void CheckHealth() const;

  Scenario sc_;
  std::string engine_;
  std::unique_ptr<RudderPolicy> policy_;
  HierarchicalController* ctrl_ = nullptr;  // policy_ when closed loop
  std::unique_ptr<EngineSim> sim_;
  LagrangeModel model_;  // the analytic engine, and the kinematics of the samples
  State analytic_state_;
  long step_ = 0, n_steps_ = 0;
};

}  // namespace stratosat

#endif  // STRATOSAT_SIM_SCENARIO_RUN_H_
