// The CLI's subcommands as functions (the executable only parses arguments), so tests can run them.
#ifndef STRATOSAT_CLI_COMMANDS_H_
#define STRATOSAT_CLI_COMMANDS_H_

#include <nlohmann/json.hpp>
#include <string>

namespace stratosat {

struct ValidateOptions {
  std::string params;  // parameter file
  std::string out;     // optional JSON file
};
// runs every engine-vs-analytic comparison; returns the figures
nlohmann::json ValidationFigures(const std::string& params_path);
int RunValidate(const ValidateOptions& o);

struct RunOptions {
  std::string scenario;
  std::string engine;  // empty: the scenario's
  std::string out;     // empty: out/<scenario name>
  bool progress = true;
};
// exit code: 0 completed, 3 diverged, 4 interrupted
int RunScenarioCommand(const RunOptions& o);

struct RenderCommandOptions {
  std::string scenario;
  std::string out;  // empty: out/<scenario name>/video.mp4
  std::string size = "1280x720";
  double fps = 30;   // [1/s]
  double speed = 0;  // simulated seconds per video second; 0: duration / 40 s
  bool progress = true;
};
// renders the scenario's MuJoCo run to an MP4; exit code 0, 3 diverged, 4 interrupted
int RunRenderCommand(const RenderCommandOptions& o);

struct ExportOptions {
  std::string params;
  std::string out;  // empty: standard output
};
int RunExport(const ExportOptions& o);

}  // namespace stratosat

#endif  // STRATOSAT_CLI_COMMANDS_H_
