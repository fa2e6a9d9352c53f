#include "cli/commands.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "env/environment.h"
#include "env/turbulent_wind.h"
#include "env/wind_profile.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "io/scenario.h"
#include "model/params.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/mjcf_builder.h"
#include "render/analytic_display.h"
#include "render/chain_display.h"
#include "render/render_run.h"
#include "render/video_encoder.h"
#include "sim/interrupt.h"
#include "sim/run_scenario.h"
#include "sim/scenario_run.h"
#include "sim/step_convergence.h"
#include "sim/wind_profile_table.h"
#include "validation/validation.h"

namespace stratosat {

namespace {

// text to standard output, checked: a closed pipe or a full disk is an output error (exit 5)
void WriteStandardOutput(const std::string& text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    const int e = errno;
    throw OutputError("standard output",
                      "could not be written: " + std::string(e ? std::strerror(e) : "error"));
  }
}

void NoteRemoved(const std::vector<std::string>& removed) {
  for (const std::string& p : removed) {
    std::cerr << "note: removed " << p << ", a temporary file left by a run that was killed\n";
  }
}

// a file output (validate --out, export-mjcf --out): checked before the work, by the rules of
// io/atomic_file.h, with a temporary file created and removed at once (the folder is writable);
// written at the end, so a signal during the work (validate takes seconds) leaves nothing behind
class FileOutput {
 public:
  // inputs: the files the command reads, with their roles; the output must be none of them
  FileOutput(const std::string& path,
             const std::vector<std::pair<std::string, std::string>>& inputs)
      : path_(path) {
    if (path.empty()) return;
    for (const auto& [input, role] : inputs) CheckNotAnInput(path, input, role);
    if (CheckOutputTarget(path) != TargetKind::kDevice) {
      TempFile probe(path);
      NoteRemoved(probe.stale_removed());
    }
  }
  void Commit(const std::string& text) {
    if (path_.empty()) return;
    AtomicFile file(path_);
    file.Write(text);
    file.Commit();
  }

 private:
  std::string path_;
};

// a subcommand stopped by SIGINT, SIGTERM or SIGHUP
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

void StopIfInterrupted() {
  if (InterruptRequested()) throw Interrupted();
}

// JSON text of j; a byte that is not UTF-8 (in a path given by the user) becomes U+FFFD instead of
// failing the dump after the work is done
std::string JsonText(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace

namespace {

// the validation's world: USSA76, superpressure, the paper's winds joined by a linear shear with a
// turning north component (levels every 1 km), Dryden gusts of 0.5 m/s
std::shared_ptr<const Air> ValidationAir(const Params& p) {
  std::vector<ProfileLevel> levels;
  for (double h = 0; h <= 50000; h += 1000) {
    levels.push_back({h, 5.0 + 25.0 * (h - 20000.0) / 15000.0, 2.0 * std::sin(h / 5000.0)});
  }
  auto profile = std::make_shared<WindProfile>(ProfileHeight::kGeometric,
                                               std::vector<ProfileSlice>{{0.0, levels}},
                                               "the validation's profile");
  DrydenParams d;
  d.seed = 20141;
  EnvironmentConfig c;
  c.atmosphere = EnvironmentConfig::Atmosphere::kUssa76;
  c.buoyancy = EnvironmentConfig::Buoyancy::kSuperpressure;
  State start;
  start.q << 0, 1000, -35000, 0, 0, 0;
  return std::make_shared<Environment>(p, c, std::make_shared<TurbulentWind>(profile, d), start);
}

TetherDragSettings DragOn(const Params& p) {
  TetherDragSettings drag;
  // the parameter file's tether drag when it gives one, else the committed file's defaults
  drag.enabled = p.d_T > 0 && p.C_Dn > 0;
  return drag;
}

}  // namespace

nlohmann::json ValidationFigures(const std::string& params_path) {
  const auto t0 = std::chrono::steady_clock::now();
  const Params p = LoadParams(params_path);
  // 100 seeded random states per set (the foundation issue asks for >= 100); a signal is noticed
  // between the comparisons (each takes a fraction of a second)
  const PointwiseErrors wide = ComparePointwise(p, 100, 0.5, 1);
  StopIfInterrupted();
  const PointwiseErrors op = ComparePointwise(p, 100, 0.02, 2);
  StopIfInterrupted();
  // 2000 s open loop, delta = 0.01 rad, from the paper's state tilted by 0.01 rad, RK4 at 0.1 s
  const TrajectoryErrors ol = CompareOpenLoop(p, TiltedStart(), 0.01, 2000.0, 0.1);
  StopIfInterrupted();
  const PendulumResult pend = PendulumPeriod(p, 1e-4, 2000.0, 0.1);
  StopIfInterrupted();
  const ConservationResult cons = Conservation(p, 2000.0, 0.1);
  StopIfInterrupted();
  // the same pointwise comparison in the real world of the atmosphere-and-winds issue: the standard
  // atmosphere, a superpressure balloon, a wind profile sheared through the tether's 15 km with
  // Dryden gusts, and the tether's drag, at random times of the maneuver
  const PointwiseErrors air =
      ComparePointwiseInAir(p, ValidationAir(p), DragOn(p), 100, 0.02, 10000.0, 3);
  StopIfInterrupted();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["params"] = params_path;
  j["mass_matrix_max_rel_err"] = wide.mass_matrix;
  j["mass_matrix_max_rel_err_operating"] = op.mass_matrix;
  j["bias_max_rel_err"] = wide.bias;
  j["bias_max_rel_err_operating"] = op.bias;
  j["generalized_force_max_rel_err"] = wide.generalized_force;
  j["generalized_force_max_rel_err_operating"] = op.generalized_force;
  j["qacc_max_rel_err"] = wide.qacc;
  j["qacc_max_rel_err_operating"] = op.qacc;
  j["open_loop_max_abs_dx_m"] = ol.max_abs_dx_m;
  j["open_loop_max_abs_dy_m"] = ol.max_abs_dy_m;
  j["open_loop_max_abs_dalpha_rad"] = ol.max_abs_dalpha_rad;
  j["open_loop_max_abs_dbeta_rad"] = ol.max_abs_dbeta_rad;
  j["open_loop_max_abs_dpsi_rad"] = ol.max_abs_dpsi_rad;
  j["open_loop_max_constraint_violation_rad"] = ol.max_constraint_violation_rad;
  j["pendulum_period_s"] = pend.period_s;
  j["pendulum_period_closed_form_s"] = pend.closed_form_s;
  j["pendulum_period_rel_err"] = pend.rel_err;
  j["air_mass_matrix_max_rel_err"] = air.mass_matrix;
  j["air_bias_max_rel_err"] = air.bias;
  j["air_generalized_force_max_rel_err"] = air.generalized_force;
  j["air_qacc_max_rel_err"] = air.qacc;
  j["energy_drift_rel"] = cons.energy_drift_rel;
  j["com_altitude_drift_m"] = cons.com_altitude_drift_m;
  j["balloon_altitude_excursion_m"] = cons.balloon_altitude_excursion_m;
  j["wall_time_s"] = wall;
  return j;
}

namespace {

// exit code 4 and the message for a subcommand that a signal stopped before it wrote anything
int ReportInterrupted() {
  std::cerr << "error: " << InterruptMessage() << " (nothing written)\n";
  return 4;
}

}  // namespace

int RunValidate(const ValidateOptions& o) {
  FileOutput file(o.out, {{o.params, "the parameter file"}});  // checked before the work
  try {
    nlohmann::json j;
    try {
      j = ValidationFigures(o.params);
    } catch (const ValidationDiverged& e) {
      // figures of a simulation MuJoCo reset would describe its reset state: none are written
      std::cerr << "error: " << o.params << ": " << e.what() << " (no figures written)\n";
      return 3;
    }
    StopIfInterrupted();
    file.Commit(JsonText(j));
    WriteStandardOutput(JsonText(j));
  } catch (const Interrupted&) {
    return ReportInterrupted();
  }
  return 0;
}

int RunScenarioCommand(const RunOptions& o) {
  const Scenario sc = LoadScenario(o.scenario);
  RunOutput out;
  out.out_dir = o.out.empty() ? "out/" + sc.name : o.out;
  out.progress = o.progress;
  out.overwrite = o.overwrite;
  out.allow_large_output = o.allow_large_output;
  // before the run, as summary.json records them (the same estimate, sim/scenario_run.h)
  for (const std::string& w : StepWarnings(ScenarioStepModes(sc, *MakeEnvironment(sc)), sc.dt)) {
    std::cerr << "warning: " << w << "\n";
  }
  const RunResult r = RunScenario(sc, o.engine, out);
  for (const std::string& n : r.notes) std::cerr << "note: " << n << "\n";
  if (!r.csv_path.empty() || !r.summary_path.empty()) {
    std::cerr << "wrote " << (r.csv_path.empty() ? "no CSV" : r.csv_path) << " and "
              << (r.summary_path.empty() ? "no summary" : r.summary_path) << "\n";
  }
  for (const std::string& t : r.track_paths) std::cerr << "wrote " << t << "\n";
  if (r.exit_code != 0 && r.summary.contains("error")) {
    std::cerr << "error: " << r.summary["error"].get<std::string>() << "\n";
  }
  for (const std::string& e : r.errors) std::cerr << "error: " << e << "\n";
  WriteStandardOutput(JsonText(r.summary));
  return r.exit_code;
}

int RunConvergeCommand(const ConvergeOptions& o) {
  const Scenario sc = LoadScenario(o.scenario);
  FileOutput file(o.out, {{sc.path, "the scenario file"},
                          {sc.params_path, "the parameter file"},
                          {sc.mjcf_path, "the scenario's MJCF"}});  // checked before the work
  ConvergenceOptions co;
  co.tolerance_tracking_m = o.tolerance_tracking;
  co.tolerance_rudder_deg = o.tolerance_rudder;
  co.engine = o.engine;
  co.steps = o.steps;
  if (o.reference_dt_given) {
    // 0 would mean the default to the study: a given value must be a step
    if (!(o.reference_dt > 0)) {
      char v[32];
      std::snprintf(v, sizeof v, "%g", o.reference_dt);
      throw InputError("command line", "--reference-dt",
                       "must be a step > 0, not " + std::string(v),
                       "a step [s] that divides the duration and the sample interval");
    }
    co.reference_dt = o.reference_dt;
  }
  ConvergenceStudy st;
  try {
    bool header = false;
    st = RunConvergenceStudy(sc, co, [&](const ConvergenceStudy& s, const ConvergenceRun& r) {
      if (!header) {
        std::cerr << sc.name << ": " << s.engine
                  << " engine, reference dt = " << s.options.reference_dt << " s, tolerances "
                  << s.options.tolerance_tracking_m << " m and " << s.options.tolerance_rudder_deg
                  << " deg\n";
        for (const StepMode& m : s.modes) std::cerr << "  " << DescribeStepMode(m) << "\n";
        std::cerr << ConvergenceTableHeader() << "\n";
        header = true;
      }
      std::cerr << ConvergenceTableRow(s, r) << "\n";
    });
  } catch (const ConvergenceInterrupted&) {
    return ReportInterrupted();
  } catch (const SimulationFailure& e) {
    if (InterruptRequested()) return ReportInterrupted();
    const double ref = co.reference_dt > 0 ? co.reference_dt : sc.dt / kReferenceRefinement;
    std::cerr << "error: the reference run (dt = " << ref << " s) failed: " << e.what()
              << " (nothing written)\n";
    return 3;
  }
  if (std::isfinite(st.chosen_dt)) {
    std::cerr << "chosen: dt = " << st.chosen_dt << " s (scenario: " << sc.dt << " s)\n";
  } else {
    std::cerr << "chosen: none (the smallest candidate is not within the tolerances)\n";
  }
  if (InterruptRequested()) return ReportInterrupted();
  const std::string text = JsonText(st.ToJson());
  if (o.out.empty()) {
    WriteStandardOutput(text);
  } else {
    file.Commit(text);
  }
  return 0;
}

int RunRenderCommand(const RenderCommandOptions& o) {
  // first: a signal during the set-up ends the render cleanly too
  ScopedInterruptHandler interrupt_handler;
  const Scenario sc = LoadScenario(o.scenario);
  RenderOptions ro;
  ParseSize(o.size, &ro.width, &ro.height);
  ro.fps = o.fps;
  // the whole run in about 40 s of video unless a speed is given
  ro.speed = o.speed_given ? o.speed : std::max(sc.duration / 40.0, 1e-3);
  ro.allow_large_output = o.allow_large_output;
  ro.out = o.out.empty() ? "out/" + sc.name + "/video.mp4" : o.out;
  ro.progress = o.progress;
  ro.style.title = sc.name;
  // every check before the first frame: options, the engine (as `run` checks it), output, ffmpeg
  VideoFrameCount(sc.duration, ro);
  ScenarioRun run(sc, o.engine);
  if (FindProgram("ffmpeg").empty()) {
    throw InputError("ffmpeg", "", "the program was not found on PATH; it encodes the video",
                     "install it, e.g. `apt-get install ffmpeg`");
  }
  // the default folder, as `run` makes it; removed again when the render leaves it empty
  struct CreatedFolders {
    std::vector<std::string> list;
    ~CreatedFolders() { RemoveEmptyFolders(list); }
  } created;
  if (o.out.empty()) created.list = EnsureDirectory("out/" + sc.name);
  CheckOutputTarget(ro.out, WriteThrough::kRefuse);
  CheckNotAnInput(ro.out, sc.path, "the scenario file");
  CheckNotAnInput(ro.out, sc.params_path, "the parameter file");
  CheckNotAnInput(ro.out, sc.mjcf_path, "the scenario's MJCF");
  // an MP4 under any other name would replace a file of another kind (a scenario, notes)
  std::string ext = std::filesystem::path(ro.out).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".mp4") {
    throw InputError(ro.out, "", "is not named as an MP4 video",
                     "a file name ending in .mp4, e.g. out/video.mp4");
  }
  NoteRemoved(RemoveStaleTemps(ro.out));
  for (const std::string& w : run.step_warnings()) std::cerr << "warning: " << w << "\n";
  const Trajectory& traj = sc.trajectory;
  const bool closed = !sc.open_loop;
  double last_delta = 0;  // the deflection of the last step (the rigid analytic model's overlay)
  auto step_to = [&](double t) {
    while (!run.done() && run.time() < t - 0.5 * sc.dt) {
      StopIfInterrupted();
      last_delta = run.Step().delta;
    }
    StopIfInterrupted();
  };
  auto advance = [&](EngineSim&, double t) { step_to(t); };
  auto overlay = [&](EngineSim& sim) {
    const State s = sim.GetState();
    Overlay ov;
    ov.t = run.time();
    ov.y = s.q[kY];
    if (closed) ov.y_d = traj.Eval(ov.t)[0];
    ov.delta = sim.Delta();
    ov.psi = s.q[kPsi];
    return ov;
  };
  std::function<double(double)> y_d;
  if (closed) y_d = [&traj](double t) { return traj.Eval(t)[0]; };
  // a segmented tether: the chain's state drawn in its display model (render/chain_display.h);
  // the analytic engines' states drawn in the MuJoCo engine's models (render/analytic_display.h)
  ModelPtr chain_display;
  std::unique_ptr<AnalyticChainDisplay> achain_display;
  std::unique_ptr<RigidDisplay> rigid_display;
  RenderSource source;
  if (ChainSim* chain = run.chain()) {
    chain_display = ChainDisplayModel(sc.params, chain->spec(), chain->model());
    source = ChainRenderSource(*chain, chain_display.get(), step_to, y_d);
  } else if (AnalyticChain* achain = run.analytic_chain()) {
    achain_display = std::make_unique<AnalyticChainDisplay>(sc.params, achain->spec());
    source = AnalyticChainRenderSource(*achain, *achain_display, step_to, y_d);
  } else if (!run.engine()) {
    rigid_display = std::make_unique<RigidDisplay>(sc.params, sc.mjcf_path);
    source = PaperStateRenderSource(
        *rigid_display, [&run] { return run.time(); }, [&run] { return run.state(); },
        [&last_delta] { return last_delta; }, step_to, y_d);
  }
  if (source.model) {
    ro.style.wind_balloon = sc.params.V35;
    ro.style.wind_sail = sc.params.V20;
  }
  try {
    const RenderStats st = source.model
                               ? RenderRun(source, sc.duration, ro)
                               : RenderRun(*run.engine(), advance, overlay, sc.duration, ro);
    std::cerr << "wrote " << ro.out << " (" << st.frames << " frames at " << ro.width << "x"
              << ro.height << ", " << st.wall_s << " s: simulate " << st.simulate_s << " s, render "
              << st.render_s << " s, waiting for the encoder " << st.encode_s
              << " s; the three overlap; " << run.engine_name() << " engine)\n";
  } catch (const SimulationFailure& e) {  // diverged, controller failed, or interrupted
    if (!InterruptRequested()) {
      std::cerr << "error: " << e.what() << " (no video written)\n";
      return 3;
    }
    std::cerr << "error: " << InterruptMessage() << " at t = " << run.time()
              << " s (no video written)\n";
    return 4;
  } catch (const std::exception& e) {
    // a signal to the whole process group stops ffmpeg too: the broken pipe or ffmpeg's failure
    // that follows is the interruption, not an error of the output
    if (!InterruptRequested()) throw;
    std::cerr << "error: " << InterruptMessage() << " at t = " << run.time()
              << " s (no video written)\n";
    return 4;
  }
  return 0;
}

int RunWindProfile(const WindProfileOptions& o) {
  const Scenario sc = LoadScenario(o.scenario);
  std::vector<std::pair<std::string, std::string>> inputs = {
      {o.scenario, "the scenario file"}, {sc.params_path, "the parameter file"}};
  if (!sc.wind.file.empty()) inputs.push_back({sc.wind.file, "the wind file"});
  FileOutput file(o.out, inputs);
  WindProfileRequest r;
  r.t = o.t;
  r.x = o.x;
  r.y = o.y;
  r.bottom = o.bottom;
  r.top = o.top;
  r.step = o.step;
  const std::string text = WindProfileCsv(sc, r);
  if (InterruptRequested()) return ReportInterrupted();
  if (o.out.empty()) {
    WriteStandardOutput(text);
  } else {
    file.Commit(text);
  }
  return 0;
}

int RunExport(const ExportOptions& o) {
  FileOutput file(o.out, {{o.params, "the parameter file"}});  // checked before the work
  const Params p = LoadParams(o.params);
  if (o.segments < 0 || o.segments > kMaxChainSegments) {
    throw InputError("command line", "--segments", "out of range: " + std::to_string(o.segments),
                     "1 <= N <= " + std::to_string(kMaxChainSegments) + " (0: the rigid model)");
  }
  ChainSpec chain;
  chain.segments = o.segments;
  const std::string xml = o.segments > 0 ? BuildChainMjcf(p, chain) : BuildMjcf(p);
  if (InterruptRequested()) return ReportInterrupted();
  if (o.out.empty()) {
    WriteStandardOutput(xml);
  } else {
    file.Commit(xml);
  }
  return 0;
}

int RunCampaignCommand(const CampaignOptions& o) {
  const MpiSession mpi;
  if (mpi.size() == 1) return RunCampaign(o, mpi);
  // one rank failing alone would leave the others waiting in a collective: it ends them all
  try {
    return RunCampaign(o, mpi);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    mpi.Abort(2);
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    mpi.Abort(5);
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    mpi.Abort(1);
    return 1;
  }
}

int RunCampaignMergeCommand(const std::vector<std::string>& dirs, const std::string& out) {
  return MergeCampaign(dirs, out);
}

}  // namespace stratosat
