// Running a scenario: the engine (MuJoCo or the analytic model) with its rudder policy, step by
// step, the samples written to timeseries.csv, the metrics of summary.json, and divergence
// detection.
#ifndef STRATOSAT_SCENARIO_RUN_H_
#define STRATOSAT_SCENARIO_RUN_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "aero.h"
#include "engine_sim.h"
#include "hierarchical_controller.h"
#include "lagrange_model.h"
#include "scenario.h"

namespace stratosat {

// a diverging simulation: the simulated time and the offending quantity
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(double t, const std::string& what)
      : std::runtime_error("diverged at t = " + std::to_string(t) + " s: " + what), time(t) {}
  double time;
};

// one row of timeseries.csv: the state at t and what the controller made of it
struct Sample {
  double t = 0;
  State s;
  double delta = 0;                             // rudder deflection applied from t on [rad]
  double y_d = NAN, beta_d = NAN, psi_d = NAN;  // references (NaN in open loop)
  AeroLoads aero;                               // at (s, delta)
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

struct RunOutput {
  std::string out_dir = "out/paper_orbit_change";
  bool progress = true;  // progress bar on stderr when it is a terminal
};

struct RunResult {
  nlohmann::json summary;
  bool completed = false;
};

// runs the scenario to its end (or divergence or interruption), writes DIR/timeseries.csv and
// DIR/summary.json (each complete or absent, never half-written)
RunResult RunScenario(const Scenario& sc, const std::string& engine, const RunOutput& out);

// the column header of timeseries.csv (names with units)
std::string TimeseriesHeader();

// SIGINT / SIGTERM end a running scenario cleanly: while a ScopedInterruptHandler lives, the
// signals only set a flag that the run loops check (RunScenario and the render command use one)
class ScopedInterruptHandler {
 public:
  ScopedInterruptHandler();
  ~ScopedInterruptHandler();
  ScopedInterruptHandler(const ScopedInterruptHandler&) = delete;
  ScopedInterruptHandler& operator=(const ScopedInterruptHandler&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};
bool InterruptRequested();

}  // namespace stratosat

#endif  // STRATOSAT_SCENARIO_RUN_H_
