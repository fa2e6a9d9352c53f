#include "io/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "control/controller_preconditions.h"
#include "io/input_error.h"
#include "io/path_component.h"
#include "io/scenario_environment.h"
#include "io/scenario_mission.h"
#include "io/toml_input.h"

namespace stratosat {

namespace {

// 15 significant digits: a suggested value reads back within kWholeStepTolerance of its grid point
std::string GridNum(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

// 6 significant digits, for derived values in messages (a stability limit)
std::string ShortNum(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// section.key holds `value` seconds, which must be a whole number of steps dt (at least min_steps)
void RequireWholeSteps(const TomlInput& in, const char* section, const char* key, double value,
                       double dt, double min_steps) {
  const double n = value / dt;  // finite: both are checked finite, dt >= kMinTimeStep
  if (WholeStepCount(value, dt) >= 0 && std::round(n) >= min_steps) return;
  const double below = std::max(std::floor(n), min_steps),
               above = std::max(std::ceil(n), min_steps);
  std::string nearest = GridNum(below * dt) + " s";
  if (above != below) nearest = GridNum(below * dt) + " or " + GridNum(above * dt) + " s";
  const std::string full = std::string(section) + "." + key;
  throw InputError(in.name(), full + TomlInput::Line(*in.Node(section, key)),
                   GridNum(value) + " s is not a whole number of time steps (" + GridNum(n) +
                       " steps of simulation.dt = " + GridNum(dt) + " s)",
                   "a whole multiple of simulation.dt" +
                       std::string(min_steps > 0 ? " of at least one step" : "") +
                       "; nearest: " + nearest);
}

std::string Resolve(const std::string& base_dir, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

// scenario.KEY: a file path, resolved against base_dir, naming a regular file that can be read.
// what: the start of the message ("no MJCF file at"), followed by the path and the reason
std::string FilePath(const TomlInput& in, const std::string& base_dir, const char* key,
                     const std::string& what, const std::string& accepted) {
  const std::string full = std::string("scenario.") + key;
  const std::string rel = in.String("scenario", key);
  const std::string line = TomlInput::Line(*in.Node("scenario", key));
  // a NUL ends the name the system sees: "params.toml\u0000x" would read params.toml
  if (rel.empty() || rel.find('\0') != std::string::npos) {
    throw InputError(in.name(), full + line,
                     rel.empty() ? "is empty" : "contains a NUL character (\\u0000)", accepted);
  }
  const std::string resolved = Resolve(base_dir, rel);
  if (const std::string why = ReadableFileProblem(resolved); !why.empty()) {
    throw InputError(in.name(), full + line, what + " " + resolved + ": " + why, accepted);
  }
  return resolved;
}

Scenario FromInput(const TomlInput& in, const std::string& base_dir) {
  const std::string& path = in.name();
  in.RejectUnknown(ScenarioLayout());
  Scenario s;
  s.path = path;
  s.name = in.String("scenario", "name");
  // the default output folder is out/NAME: one safe path component
  if (const std::string why = PathComponentProblem(s.name); !why.empty()) {
    throw InputError(path, "scenario.name" + TomlInput::Line(*in.Node("scenario", "name")), why,
                     kPathComponentAccepted);
  }
  // free text, but text: a number or a table there is a mistake in the file
  if (in.Has("scenario", "description")) in.String("scenario", "description");
  // the files the scenario names are checked here, so that a missing, unreadable or special file
  // is reported under the scenario's key; what is wrong inside them, by their own loaders
  s.params_path = FilePath(in, base_dir, "params", "the parameter file",
                           "a parameter file (TOML), relative to the scenario file");
  if (in.Has("scenario", "mjcf")) {
    s.mjcf_path = FilePath(in, base_dir, "mjcf", "no MJCF file at",
                           "an MJCF file, relative to the scenario file; leave the key out to "
                           "generate the MJCF from the parameters");
  }
  s.params = LoadParams(s.params_path);
  ApplyParamOverrides(in, &s.params);  // [params.SECTION] KEY = value

  // initial state: the operating range of the paper's model (tether angles, yaw) and the atmosphere
  const char* q_keys[6] = {"x", "y", "z", "alpha", "beta", "psi"};
  const char* qd_keys[6] = {"xd", "yd", "zd", "alphad", "betad", "psid"};
  const double q_lo[6] = {-1e7, -1e7, -60000, -1.0, -1.0, -M_PI};
  const double q_hi[6] = {1e7, 1e7, 0, 1.0, 1.0, M_PI};
  const char* q_unit[6] = {"m", "m", "m (z down: -altitude)", "rad", "rad", "rad"};
  const double qd_max[6] = {200, 200, 50, 0.1, 0.1, 10};
  const char* qd_unit[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  for (int i = 0; i < 6; ++i) {
    s.initial.q[i] = in.Number("initial", q_keys[i], q_lo[i], false, q_hi[i], q_unit[i]);
    s.initial.qd[i] = in.Number("initial", qd_keys[i], -qd_max[i], false, qd_max[i], qd_unit[i]);
  }
  // the sail must hang above the ground
  if (-(s.initial.q[kZ]) -
          s.params.l * std::cos(s.initial.q[kAlpha]) * std::cos(s.initial.q[kBeta]) <=
      0) {
    throw InputError(path, "initial.z", "the sail would be below the ground",
                     "altitude -z > l cos(alpha) cos(beta)");
  }
  // the world: atmosphere, buoyancy, wind field (its files read now), tether drag
  ReadScenarioEnvironment(in, base_dir, &s);

  if (HasMission(in)) {
    // [mission]: the trajectory and the duration from the target latitudes and duration_days
    s.dt = in.Number("simulation", "dt", kMinTimeStep, false, kMaxTimeStep, "s");
    ReadMission(in, &s);
    const std::string where =
        "mission.duration_days" + TomlInput::Line(*in.Node("mission", "duration_days"));
    if (s.duration / s.dt > kMaxSteps) {
      throw InputError(path, where,
                       "duration / dt = " + GridNum(s.duration / s.dt) + " steps: more than 1e9",
                       "duration_days * 86400 / simulation.dt <= 1e9");
    }
    if (WholeStepCount(s.duration, s.dt) < 0) {
      throw InputError(
          path, where,
          GridNum(s.duration) + " s is not a whole number of time steps of " + GridNum(s.dt) + " s",
          "a duration of whole steps of simulation.dt");
    }
  } else {
    const std::string kind = in.Choice("trajectory", "kind", {"tanh", "constant"});
    s.trajectory.kind = kind == "tanh" ? Trajectory::Kind::kTanh : Trajectory::Kind::kConstant;
    s.trajectory.P_A = in.Number("trajectory", "P_A", -1e6, false, 1e6, "m");
    // P_B and t_s: required by "tanh"; with "constant" they are unused, but a value written there is
    // still held to the same rules (a NaN or a string is a mistake in the file either way)
    const bool tanh = s.trajectory.kind == Trajectory::Kind::kTanh;
    if (tanh || in.Has("trajectory", "P_B")) {
      const double P_B = in.Number("trajectory", "P_B", -1e6, false, 1e6, "m");
      if (tanh) s.trajectory.P_B = P_B;
    }
    if (tanh || in.Has("trajectory", "t_s")) {
      const double t_s = in.Number("trajectory", "t_s", 0, true, 1e7, "s");
      if (tanh) s.trajectory.t_s = t_s;
    }

    s.duration = in.Number("simulation", "duration", 0, false, 1e7, "s");
    s.dt = in.Number("simulation", "dt", kMinTimeStep, false, kMaxTimeStep, "s");
    // the step count is checked in double before it becomes an integer
    if (s.duration / s.dt > kMaxSteps) {
      throw InputError(
          path, "simulation.duration" + TomlInput::Line(*in.Node("simulation", "duration")),
          "duration / dt = " + GridNum(s.duration / s.dt) + " steps: more than 1e9 steps",
          "duration / dt <= 1e9");
    }
    RequireWholeSteps(in, "simulation", "duration", s.duration, s.dt, 0);
  }
  s.integrator = in.Choice("simulation", "integrator", {"RK4", "Euler"});
  s.engine = in.Choice("simulation", "engine", {"mujoco", "analytic"});
  if (s.engine == "analytic" && s.integrator != "RK4") {
    throw InputError(path, "simulation.integrator", "the analytic model integrates with RK4 only",
                     "RK4 with engine = \"analytic\"");
  }
  // a segmented tether (mujoco/chain_sim.h): MuJoCo with its own RK4, its MJCF generated
  if (s.tether_model.segmented) {
    const char* why = s.engine != "mujoco"    ? "simulation.engine"
                      : s.integrator != "RK4" ? "simulation.integrator"
                      : !s.mjcf_path.empty()  ? "scenario.mjcf"
                                              : nullptr;
    if (why) {
      throw InputError(path, why,
                       "tether.model = \"segments\" runs only in MuJoCo with RK4 and its "
                       "generated MJCF",
                       "engine = \"mujoco\", integrator = \"RK4\", no scenario.mjcf");
    }
  }

  const std::string ckind = in.Choice("controller", "kind", {"hierarchical", "open_loop"});
  s.open_loop = ckind == "open_loop";
  // every key is held to its rules when it is present; the keys of the other kind of controller
  // are then read and dropped (open loop: the hierarchical options and gains; closed loop: delta)
  const bool closed = !s.open_loop;
  ControllerConfig read;  // what the file says, whichever controller runs
  if (s.open_loop || in.Has("controller", "delta")) {
    const double delta = in.Number("controller", "delta", -s.params.delta_max, false,
                                   s.params.delta_max, "rad (rudder.delta_max)");
    if (s.open_loop) s.open_loop_delta = delta;
  }
  if (closed || in.Has("controller", "tether_relation")) {
    read.tether_relation = in.Choice("controller", "tether_relation", {"paper", "rod"}) == "paper"
                               ? ControllerConfig::TetherRelation::kPaper
                               : ControllerConfig::TetherRelation::kRod;
  }
  if (closed || in.Has("controller", "feedforward")) {
    read.feedforward = in.Choice("controller", "feedforward", {"design_model", "none"}) == "none"
                           ? ControllerConfig::Feedforward::kNone
                           : ControllerConfig::Feedforward::kDesignModel;
  }
  // optional (default "paper"): the improved design model with the rudder's reaction
  if (in.Has("controller", "sail_force_model")) {
    read.sail_force_model =
        in.Choice("controller", "sail_force_model", {"paper", "rudder_reaction"}) == "paper"
            ? ControllerConfig::SailForceModel::kPaper
            : ControllerConfig::SailForceModel::kRudderReaction;
  }
  // gains must be positive for the closed loops (5), (11), (18) to be stable
  const struct {
    const char* key;
    double ControllerConfig::*field;
    const char* unit;
  } gains[6] = {
      {"k_d1", &ControllerConfig::k_d1, "1/s"}, {"k_p1", &ControllerConfig::k_p1, "1/s^2"},
      {"k_d2", &ControllerConfig::k_d2, "1/s"}, {"k_p2", &ControllerConfig::k_p2, "1/s^2"},
      {"k_d3", &ControllerConfig::k_d3, "1/s"}, {"k_p3", &ControllerConfig::k_p3, "1/s^2"}};
  for (const auto& g : gains) {
    if (closed || in.Has("controller", g.key)) {
      read.*(g.field) = in.Number("controller", g.key, 0, true, 100, g.unit);
    }
  }
  if (closed || in.Has("controller", "design_air")) {
    const std::string d =
        in.Has("controller", "design_air")
            ? in.Choice("controller", "design_air", {"paper", "measured", "oracle"})
            : "measured";
    read.design_air = d == "paper"    ? ControllerConfig::DesignAir::kPaper
                      : d == "oracle" ? ControllerConfig::DesignAir::kOracle
                                      : ControllerConfig::DesignAir::kMeasured;
  }
  if (closed) s.controller = read;
  s.sample_interval = in.Number("output", "sample_interval", 0, true, 1e6, "s");
  RequireWholeSteps(in, "output", "sample_interval", s.sample_interval, s.dt, 1);
  // the whole run inside the wind data's times (a gridded file's)
  CheckEnvironmentSpan(in, s);

  // closed loop: parameter values that leave one of the controller's laws undefined
  if (!s.open_loop) {
    const std::vector<ControllerProblem> problems =
        ControllerProblems(s.params, s.controller, s.trajectory, s.dt, s.initial);
    if (!problems.empty()) {
      const ControllerProblem& pr = problems.front();
      if (pr.source == ControllerProblem::Source::kParams) {
        // a value the scenario set in [params.SECTION] is named there, not in the parameter file
        const size_t dot = pr.key.find('.');
        const std::string section = "params." + pr.key.substr(0, dot), key = pr.key.substr(dot + 1);
        if (const toml::node* n = in.Node(section, key)) {
          throw InputError(path, "params." + pr.key + TomlInput::Line(*n),
                           pr.problem + "; the scenario runs the hierarchical controller",
                           pr.accepted);
        }
        throw InputError(
            s.params_path, pr.key,
            pr.problem + "; the scenario " + path + " runs the hierarchical controller",
            pr.accepted);
      }
      const size_t dot = pr.key.find('.');
      const toml::node* n = in.Node(pr.key.substr(0, dot), pr.key.substr(dot + 1));
      throw InputError(path, pr.key + (n ? TomlInput::Line(*n) : ""), pr.problem, pr.accepted);
    }
  }

  // the step against the run's fastest modes: at or beyond a stability limit the run would be
  // wrong (an alternating rudder, a saturated command) while looking like a result
  const std::vector<StepMode> modes = ScenarioStepModes(s, *MakeEnvironment(s));
  if (const StepMode* m = RefusingMode(modes, s.dt)) {
    throw InputError(path, "simulation.dt" + TomlInput::Line(*in.Node("simulation", "dt")),
                     GridNum(s.dt) + " s is at or beyond the stability limit " +
                         ShortNum(m->limit_s) + " s of " + m->name,
                     "simulation.dt < " + ShortNum(m->limit_s) + " s (at most " +
                         ShortNum(m->warn_s) + " s without a warning)" +
                         (m->key == "yaw_loop" ? ", or a smaller controller.k_d3" : ""));
  }
  return s;
}

}  // namespace

std::map<std::string, std::vector<std::string>> ScenarioLayout() {
  std::map<std::string, std::vector<std::string>> layout = {
      {"scenario", {"name", "params", "mjcf", "description"}},
      {"initial",
       {"x", "y", "z", "alpha", "beta", "psi", "xd", "yd", "zd", "alphad", "betad", "psid"}},
      {"trajectory", {"kind", "P_A", "P_B", "t_s"}},
      {"simulation", {"duration", "dt", "integrator", "engine"}},
      {"controller",
       {"kind", "delta", "tether_relation", "feedforward", "sail_force_model", "design_air", "k_d1",
        "k_p1", "k_d2", "k_p2", "k_d3", "k_p3"}},
      {"output", {"sample_interval"}},
  };
  for (auto& [sec, keys] : EnvironmentLayout()) layout[sec] = keys;
  for (auto& [sec, keys] : ParamOverrideLayout()) layout[sec] = keys;
  for (auto& [sec, keys] : MissionLayout()) layout[sec] = keys;
  return layout;
}

std::vector<StepMode> ScenarioStepModes(const Scenario& sc, const Air& air) {
  StepStabilityInput in;
  in.params = sc.params;
  in.air = &air;
  in.initial = sc.initial;
  in.closed_loop = !sc.open_loop;
  in.controller = sc.controller;
  in.open_loop_delta = sc.open_loop_delta;
  in.scheme = sc.integrator == "Euler" ? StepScheme::kSemiImplicitEuler : StepScheme::kRk4;
  if (sc.tether_model.segmented) {
    in.tether_segments = sc.tether_model.segments;
    in.tether_EA = sc.tether_model.EA;
  }
  return StepModes(in);
}

long WholeStepCount(double span, double dt) {
  const double n = span / dt;
  if (!(n >= 0.0 && n <= 1e15)) return -1;  // checked in double before the conversion
  const double whole = std::round(n);
  if (!(std::fabs(n - whole) <= kWholeStepTolerance * n)) return -1;
  return static_cast<long>(whole);
}

Scenario ParseScenario(const std::string& toml_text, const std::string& name,
                       const std::string& base_dir) {
  return FromInput(TomlInput(toml_text, name), base_dir);
}

Scenario ScenarioFromInput(const TomlInput& in, const std::string& base_dir) {
  return FromInput(in, base_dir);
}

Scenario LoadScenario(const std::string& path) {
  return FromInput(TomlInput::FromFile(path), std::filesystem::path(path).parent_path().string());
}

}  // namespace stratosat
