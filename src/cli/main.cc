// stratosat: command-line front end.
//
//   stratosat validate [--params FILE] [--out FILE.json]   engine vs analytic figures as JSON
//   stratosat run SCENARIO [--out DIR] [--engine mujoco|analytic] [--overwrite]
//                          [--allow-large-output]          -> DIR/timeseries.csv, DIR/summary.json
//   stratosat converge SCENARIO [--tolerance-tracking M] [--tolerance-rudder DEG]
//                               [--reference-dt S] [--steps S,S...] [--engine mujoco|analytic]
//                               [--out FILE.json]
//                                                          the largest step within the tolerances
//   stratosat render SCENARIO [--out FILE.mp4] [--size WxH] [--fps F] [--speed N]
//                             [--engine mujoco|analytic] [--allow-large-output]
//                                                          headless MP4 of the run
//   stratosat campaign CAMPAIGN.toml [--out DIR] [--jobs N] [--shard I/N] [--resume]
//                      [--keep-worst N] [--members N]   Monte Carlo and sweeps (README)
//   stratosat campaign merge DIR... --out DIR              shard folders -> one campaign's results
//   stratosat export-mjcf [--params FILE] [--out FILE.xml] [--segments N]  the MJCF generated
//                                                            from the parameters
//
// Exit codes: 0 success, 1 internal error, 2 bad input (files, options, output paths), 3 diverged,
// 4 interrupted (SIGINT, SIGTERM or SIGHUP), 5 an output could not be written (disk full, file
// size limit, I/O error, ffmpeg failed, a closed standard output).
//
// SIGPIPE and SIGXFSZ are ignored: a write to a closed pipe or beyond the file-size limit (ulimit
// -f) then fails with EPIPE or EFBIG, which is reported (exit 5), instead of killing the program.
// SIGINT, SIGTERM and SIGHUP are caught from the start of main (sim/interrupt.h) for every
// subcommand: each ends with exit code 4 and writes nothing half-done.
//
// Every option's value must be non-empty: `--out ''` is an error, not the default.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "sim/interrupt.h"

namespace {

// A closed standard stream (`>&-`) would be reused by the first file opened, so a message meant
// for stderr could land in an output file. Each closed one is held by /dev/null opened in the
// direction it cannot be used in: writes to a closed stdout still fail (EBADF, exit 5), as before.
void HoldClosedStandardStreams() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int held = open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
    if (held >= 0 && held != fd) {
      dup2(held, fd);
      close(held);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace stratosat;
  // first: a signal from here on ends the program with exit code 4 (sim/interrupt.h)
  ScopedInterruptHandler interrupt_handler;
  UnblockInterruptSignals();  // one pending since the start is handled now
  HoldClosedStandardStreams();
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"stratosat: stratospheric satellite simulator (Xu & Huo 2014)"};
  app.require_subcommand(1);
  const std::string default_params = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";

  ValidateOptions vo;
  vo.params = default_params;
  auto* validate = app.add_subcommand("validate", "engine-vs-analytic comparison, printed as JSON");
  validate->add_option("--params", vo.params, "parameter file (TOML)");
  validate->add_option("--out", vo.out, "also write the JSON to this file");

  RunOptions ro;
  auto* run = app.add_subcommand("run", "run a scenario -> DIR/timeseries.csv, DIR/summary.json");
  run->add_option("scenario", ro.scenario,
                  "scenario file (TOML), e.g. scenarios/paper_orbit_change.toml")
      ->required();
  run->add_option("--engine", ro.engine, "mujoco or analytic (default: the scenario's)");
  run->add_option("--out", ro.out, "output folder (default: out/<scenario name>)");
  run->add_flag(
      "--no-progress", [&](std::int64_t) { ro.progress = false; }, "no progress bar");
  run->add_flag("--overwrite", ro.overwrite,
                "replace the results in an occupied output folder (a failed run keeps complete "
                "results and writes timeseries.partial.csv, summary.partial.json)");
  run->add_flag("--allow-large-output", ro.allow_large_output,
                "write a timeseries.csv estimated above 2 GiB");

  ConvergeOptions co;
  auto* converge = app.add_subcommand(
      "converge", "the largest time step whose results agree with a fine reference (JSON)");
  converge->add_option("scenario", co.scenario, "scenario file (TOML)")->required();
  converge->add_option("--tolerance-tracking", co.tolerance_tracking,
                       "largest tracking-error difference from the reference [m] (default 1e-4)");
  converge->add_option("--tolerance-rudder", co.tolerance_rudder,
                       "largest rudder-peak difference from the reference [deg] (default 1e-3)");
  converge->add_option_function<double>(
      "--reference-dt",
      [&](const double& v) {
        co.reference_dt = v;
        co.reference_dt_given = true;
      },
      "the reference's step [s] (default: the scenario's dt / 8)");
  converge
      ->add_option("--steps", co.steps,
                   "run only these candidate steps [s], e.g. --steps 0.25,0.5 (default: "
                   "every sample_interval / 2^a 5^b above the reference)")
      ->delimiter(',');
  converge->add_option("--engine", co.engine, "mujoco or analytic (default: the scenario's)");
  converge->add_option("--out", co.out, "write the JSON to this file instead of standard output");

  RenderCommandOptions vo2;
  auto* render = app.add_subcommand("render", "render a scenario's run to an MP4 (headless)");
  render->add_option("scenario", vo2.scenario, "scenario file (TOML)")->required();
  render->add_option("--engine", vo2.engine, "mujoco or analytic (default: the scenario's)");
  render->add_option("--out", vo2.out, "video file (default: out/<scenario name>/video.mp4)");
  render->add_option("--size", vo2.size, "frame size WxH (default 1280x720)");
  render->add_option("--fps", vo2.fps, "frames per second (default 30)");
  render->add_option_function<double>(
      "--speed",
      [&](const double& v) {
        vo2.speed = v;
        vo2.speed_given = true;
      },
      "simulated seconds per video second (default: the run in 40 s of video)");
  render->add_flag(
      "--no-progress", [&](std::int64_t) { vo2.progress = false; }, "no progress bar");
  render->add_flag("--allow-large-output", vo2.allow_large_output,
                   "render a video of more than 100000 frames");

  WindProfileOptions wo;
  auto* wind = app.add_subcommand(
      "wind-profile", "print a scenario's wind (without gusts) and density against altitude, CSV");
  wind->add_option("scenario", wo.scenario, "scenario file (TOML)")->required();
  wind->add_option("--time", wo.t, "time since the scenario's start [s] (default 0)");
  wind->add_option("--x", wo.x, "east of the origin [m] (default 0)");
  wind->add_option("--y", wo.y, "south of the origin [m] (default 0)");
  wind->add_option("--bottom", wo.bottom, "lowest altitude [m] (default 0)");
  wind->add_option("--top", wo.top, "highest altitude [m] (default 50000)");
  wind->add_option("--step", wo.step, "altitude step [m] (default 250)");
  wind->add_option("--out", wo.out, "output file (default: standard output)");

  CampaignOptions cao;
  auto* campaign = app.add_subcommand(
      "campaign", "run a campaign (Monte Carlo, sweeps) -> DIR/members.csv, DIR/campaign.json");
  campaign->add_option("campaign", cao.campaign, "campaign file (TOML)");
  campaign->add_option("--out", cao.out, "output folder (default: out/<campaign name>)");
  campaign->add_option("--jobs", cao.jobs, "threads (default: every core)");
  campaign->add_option("--shard", cao.shard, "run shard I of N (0 <= I < N) into its own folder");
  campaign->add_flag("--resume", cao.resume, "continue the campaign recorded in the folder");
  campaign->add_option("--keep-worst", cao.keep_worst,
                       "write the time series of the N worst members (default: the file's)");
  campaign->add_option("--members", cao.members,
                       "members per sweep point instead of the file's (a smaller campaign)");
  campaign->add_flag(
      "--no-progress", [&](std::int64_t) { cao.progress = false; }, "no progress bar");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge =
      campaign->add_subcommand("merge", "combine shard folders into one campaign's results");
  merge->add_option("dirs", merge_dirs, "shard folders")->required();
  merge->add_option("--out", merge_out, "output folder")->required();

  ExportOptions eo;
  eo.params = default_params;
  auto* exp = app.add_subcommand("export-mjcf", "write the MJCF generated from the parameters");
  exp->add_option("--params", eo.params, "parameter file (TOML)");
  exp->add_option("--out", eo.out, "output file (default: standard output)");
  exp->add_option("--segments", eo.segments,
                  "a segmented tether of N segments (default 0: the rigid rod)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // no subcommand recognised: name the word given and list the accepted subcommands
    const std::string first = argc > 1 ? argv[1] : "";
    if (e.get_exit_code() != 0 && app.get_subcommands().empty() && first.rfind('-', 0) != 0) {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      const std::string problem = first.empty() ? "missing" : "unknown \"" + first + "\"";
      std::cerr << "error: " << InputError::Format("command line", "subcommand", problem, names)
                << "\n";
      return 2;
    }
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // an option given with an empty value (--out "", --engine "", a scenario "") is a mistake, not
  // the option left out: an empty --out would otherwise write to the default place
  for (const CLI::App* sub : app.get_subcommands()) {
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->get_type_size_max() == 0) continue;  // a flag
      for (const std::string& v : opt->results()) {
        if (!v.empty()) continue;
        const std::string name = opt->get_name().empty() ? "argument" : opt->get_name();
        std::cerr << "error: "
                  << InputError::Format("command line", name, "is empty", opt->get_description())
                  << "\n";
        return 2;
      }
    }
  }
  try {
    if (*validate) return RunValidate(vo);
    if (*run) return RunScenarioCommand(ro);
    if (*converge) return RunConvergeCommand(co);
    if (*render) return RunRenderCommand(vo2);
    if (*exp) return RunExport(eo);
    if (*wind) return RunWindProfile(wo);
    if (*merge) return RunCampaignMergeCommand(merge_dirs, merge_out);
    if (*campaign) {
      if (cao.campaign.empty()) {
        throw InputError("command line", "campaign", "missing", "a campaign file (TOML)");
      }
      return RunCampaignCommand(cao);
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
