// A scenario run to its end with its outputs: DIR/timeseries.csv and DIR/summary.json.
#ifndef STRATOSAT_SIM_RUN_SCENARIO_H_
#define STRATOSAT_SIM_RUN_SCENARIO_H_

#include <nlohmann/json.hpp>
#include <string>

#include "io/scenario.h"

namespace stratosat {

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

}  // namespace stratosat

#endif  // STRATOSAT_SIM_RUN_SCENARIO_H_
