#include "sim/run_scenario.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "io/atomic_file.h"
#include "sim/interrupt.h"
#include "sim/run_metrics.h"
#include "sim/sample.h"
#include "sim/scenario_run.h"

namespace stratosat {

RunResult RunScenario(const Scenario& sc, const std::string& engine, const RunOutput& out) {
  ScenarioRun run(sc, engine);
  EnsureDirectory(out.out_dir);
  AtomicFile csv(out.out_dir + "/timeseries.csv");
  csv.stream() << TimeseriesHeader() << '\n';

  ScopedInterruptHandler interrupt_handler;
  const bool bar = out.progress && isatty(STDERR_FILENO);

  RunMetrics metrics;
  const long every = std::max(1L, std::lround(sc.sample_interval / sc.dt));
  std::string status = "completed";
  std::string error;
  std::optional<RunFailure> failure;
  const auto t0 = std::chrono::steady_clock::now();
  int last_pct = -1;
  try {
    while (!run.done()) {
      if (InterruptRequested()) {
        status = "interrupted";
        error = "interrupted by a signal at t = " + std::to_string(run.time()) + " s";
        break;
      }
      const long k = run.steps_taken();
      const Sample s = run.Step();
      metrics.Add(s);
      if (k % every == 0) WriteRow(csv.stream(), s);
      if (bar) {
        const int pct = static_cast<int>(100 * run.steps_taken() / std::max(1L, run.total_steps()));
        if (pct != last_pct) {
          last_pct = pct;
          std::fprintf(stderr, "\r%s [%-50s] %3d%%", sc.name.c_str(),
                       std::string(pct / 2, '#').c_str(), pct);
        }
      }
    }
    if (status == "completed") {
      const Sample s = run.FinalSample();
      metrics.AddFinal(s);
      WriteRow(csv.stream(), s);
    }
  } catch (const SimulationFailure& e) {
    status = e.failure.status;  // "diverged" or "controller_failed"
    error = e.what();
    failure = e.failure;
    // the last finite state's row ends the CSV (a failure at the first step: the initial state)
    if (e.failure.has_last_sample) WriteRow(csv.stream(), e.failure.last_sample);
  }
  if (bar) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  RunResult r;
  r.completed = status == "completed";
  r.summary = metrics.ToJson();
  r.summary["scenario"] = sc.path;
  r.summary["engine"] = run.engine_name();
  r.summary["dt_s"] = sc.dt;
  r.summary["duration_s"] = sc.duration;
  r.summary["steps"] = run.steps_taken();
  r.summary["simulated_time_s"] = run.time();
  r.summary["status"] = status;
  r.summary["completed"] = r.completed;
  if (!error.empty()) r.summary["error"] = error;
  if (failure) failure->AddTo(r.summary);
  r.summary["wall_time_s"] = wall;
  // null for a run of no steps (nothing was simulated to compare with the wall time)
  r.summary["real_time_factor"] =
      wall > 0 && run.steps_taken() > 0 ? nlohmann::json(run.time() / wall) : nlohmann::json();
  // the rows so far stay in the CSV whatever the outcome; summary.json says how the run ended
  csv.Commit();
  AtomicFile js(out.out_dir + "/summary.json");
  js.stream() << r.summary.dump(2) << '\n';
  js.Commit();
  return r;
}

}  // namespace stratosat
