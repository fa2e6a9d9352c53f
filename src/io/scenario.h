// A scenario file (TOML, scenarios/*.toml): parameter set, initial state, desired trajectory,
// duration, time step, integrator, engine, controller options and outputs. See
// scenarios/paper_orbit_change.toml for the annotated format.
#ifndef STRATOSAT_IO_SCENARIO_H_
#define STRATOSAT_IO_SCENARIO_H_

#include <string>

#include "control/controller_config.h"
#include "control/trajectory.h"
#include "model/params.h"
#include "model/state.h"

namespace stratosat {

struct Scenario {
  std::string path;  // the scenario file
  std::string name;
  std::string params_path;  // resolved relative to the scenario file
  std::string mjcf_path;    // empty: generate the MJCF from the parameters
  Params params;
  State initial;
  Trajectory trajectory;
  double duration = 0;             // [s]
  double dt = 0;                   // [s]
  std::string integrator = "RK4";  // "RK4" or "Euler"
  std::string engine = "mujoco";   // "mujoco" or "analytic"
  bool open_loop = false;
  double open_loop_delta = 0;  // [rad]
  ControllerConfig controller;
  double sample_interval = 1.0;  // [s]
};

// Reads and validates a scenario file (and the parameter file it names). Throws InputError.
Scenario LoadScenario(const std::string& path);

// Same, from TOML text: `name` is the FILE of the messages (and Scenario::path); the relative paths
// scenario.params and scenario.mjcf are resolved against base_dir. The parameter file it names is
// still read from disk. LoadScenario(path) = ParseScenario(text of path, path, folder of path).
Scenario ParseScenario(const std::string& toml_text, const std::string& name,
                       const std::string& base_dir);

// Largest accepted time step [s]: RK4's stability limit for the sail's fastest mode (the yaw loop,
// |s| ~ 2-3 1/s) is |s| dt < 2.8, and the controller's zero-order hold must stay well below the yaw
// loop's time constant of 0.5 s.
inline constexpr double kMaxTimeStep = 0.5;

}  // namespace stratosat

#endif  // STRATOSAT_IO_SCENARIO_H_
