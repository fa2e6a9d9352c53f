// The CLI's subcommands as functions (the executable only parses arguments), so tests can run them.
#ifndef STRATOSAT_COMMANDS_H_
#define STRATOSAT_COMMANDS_H_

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

struct ExportOptions {
  std::string params;
  std::string out;  // empty: standard output
};
int RunExport(const ExportOptions& o);

}  // namespace stratosat

#endif  // STRATOSAT_COMMANDS_H_
