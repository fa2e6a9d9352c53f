// The CLI's subcommands as functions (the executable only parses arguments), so tests can run them.
#ifndef STRATOSAT_CLI_COMMANDS_H_
#define STRATOSAT_CLI_COMMANDS_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/campaign_runner.h"

namespace stratosat {

struct ValidateOptions {
  std::string params;  // parameter file
  std::string out;     // optional JSON file
};
// runs every engine-vs-analytic comparison; returns the figures (throws ValidationDiverged when a
// comparison's MuJoCo simulation warned or left the finite numbers, validation.h)
nlohmann::json ValidationFigures(const std::string& params_path);
// exit code: 0, or 3 when a comparison diverged (nothing written then)
int RunValidate(const ValidateOptions& o);

struct RunOptions {
  std::string scenario;
  std::string engine;  // empty: the scenario's
  std::string out;     // empty: out/<scenario name>
  bool progress = true;
  bool overwrite = false;           // --overwrite: an occupied folder (sim/run_scenario.h)
  bool allow_large_output = false;  // --allow-large-output: a CSV above 2 GiB
};
// exit code: 0 completed, 3 diverged, 4 interrupted, 5 an output could not be written
int RunScenarioCommand(const RunOptions& o);

struct ConvergeOptions {
  std::string scenario;
  double tolerance_tracking = 1e-4;  // [m] (sim/step_convergence.h)
  double tolerance_rudder = 1e-3;    // [deg]
  double reference_dt = 0;           // [s] when reference_dt_given
  bool reference_dt_given = false;   // false: the scenario's dt / 8
  std::vector<double> steps;         // --steps: the candidates (empty: the procedure's list)
  std::string engine;                // empty: the scenario's
  std::string out;                   // empty: the JSON on standard output
};
// the step-convergence study of the scenario (sim/step_convergence.h): the table on stderr as it
// runs, the JSON on standard output or in `out`. Exit code 0 (also when no candidate is within:
// "chosen_dt_s" is null then), 3 the reference run failed, 4 interrupted, 5 the JSON could not be
// written; bad input throws InputError (exit 2) before any run.
int RunConvergeCommand(const ConvergeOptions& o);

struct RenderCommandOptions {
  std::string scenario;
  std::string out;     // empty: out/<scenario name>/video.mp4
  std::string engine;  // "mujoco" or "analytic"; empty: the scenario's (as RunOptions::engine)
  std::string size = "1280x720";
  double fps = 30;           // [1/s]
  double speed = 0;          // simulated seconds per video second (when speed_given)
  bool speed_given = false;  // false: duration / 40 s (the run in 40 s of video)
  bool progress = true;
  bool allow_large_output = false;  // --allow-large-output: more than 100000 frames
};
// renders the scenario's run on its engine to an MP4 (the analytic engines' states drawn in the
// MuJoCo engine's models, render/analytic_display.h); exit code 0, 3 diverged, 4 interrupted, 5 the video
// could not be written, 4 interrupted. The options, the output (a regular file or a new name ending
// in .mp4 in an existing, writable folder, none of the scenario's input files; the default
// out/<scenario name>/ is created, and removed again when left empty) and ffmpeg are checked
// before the first frame.
int RunRenderCommand(const RenderCommandOptions& o);

struct WindProfileOptions {
  std::string scenario;
  std::string out;  // empty: standard output
  double t = 0, x = 0, y = 0, bottom = 0, top = 50000, step = 250;
};
int RunWindProfile(const WindProfileOptions& o);

struct ExportOptions {
  std::string params;
  std::string out;   // empty: standard output
  int segments = 0;  // > 0: the segmented tether's MJCF (mujoco/chain_mjcf.h) with N segments
};
int RunExport(const ExportOptions& o);

// `stratosat campaign` (campaign/campaign_runner.h) in the MPI world the process was started in
int RunCampaignCommand(const CampaignOptions& o);
// `stratosat campaign merge DIR... --out OUT`
int RunCampaignMergeCommand(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace stratosat

#endif  // STRATOSAT_CLI_COMMANDS_H_
