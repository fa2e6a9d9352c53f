#include "io/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "control/controller_preconditions.h"
#include "io/input_error.h"
#include "io/path_component.h"
#include "io/toml_input.h"

namespace stratosat {

namespace {

// 15 significant digits: a suggested value reads back within kWholeStepTolerance of its grid point
std::string GridNum(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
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

Scenario FromInput(const TomlInput& in, const std::string& base_dir) {
  const std::string& path = in.name();
  in.RejectUnknown({
      {"scenario", {"name", "params", "mjcf", "description"}},
      {"initial",
       {"x", "y", "z", "alpha", "beta", "psi", "xd", "yd", "zd", "alphad", "betad", "psid"}},
      {"trajectory", {"kind", "P_A", "P_B", "t_s"}},
      {"simulation", {"duration", "dt", "integrator", "engine"}},
      {"controller",
       {"kind", "delta", "tether_relation", "feedforward", "sail_force_model", "k_d1", "k_p1",
        "k_d2", "k_p2", "k_d3", "k_p3"}},
      {"output", {"sample_interval"}},
  });
  Scenario s;
  s.path = path;
  s.name = in.String("scenario", "name");
  // the default output folder is out/NAME: one safe path component
  if (const std::string why = PathComponentProblem(s.name); !why.empty()) {
    throw InputError(path, "scenario.name" + TomlInput::Line(*in.Node("scenario", "name")), why,
                     kPathComponentAccepted);
  }
  s.params_path = Resolve(base_dir, in.String("scenario", "params"));
  if (in.Has("scenario", "mjcf")) {
    // checked here so the message names the scenario key; MuJoCo reports what is wrong inside it
    s.mjcf_path = Resolve(base_dir, in.String("scenario", "mjcf"));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.mjcf_path, ec)) {
      throw InputError(path, "scenario.mjcf" + TomlInput::Line(*in.Node("scenario", "mjcf")),
                       "no MJCF file at " + s.mjcf_path,
                       "an MJCF file, relative to the scenario file; leave the key out to generate "
                       "the MJCF from the parameters");
    }
  }
  s.params = LoadParams(s.params_path);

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

  const std::string kind = in.Choice("trajectory", "kind", {"tanh", "constant"});
  s.trajectory.kind = kind == "tanh" ? Trajectory::Kind::kTanh : Trajectory::Kind::kConstant;
  s.trajectory.P_A = in.Number("trajectory", "P_A", -1e6, false, 1e6, "m");
  if (s.trajectory.kind == Trajectory::Kind::kTanh) {
    s.trajectory.P_B = in.Number("trajectory", "P_B", -1e6, false, 1e6, "m");
    s.trajectory.t_s = in.Number("trajectory", "t_s", 0, true, 1e7, "s");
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
  s.integrator = in.Choice("simulation", "integrator", {"RK4", "Euler"});
  s.engine = in.Choice("simulation", "engine", {"mujoco", "analytic"});
  if (s.engine == "analytic" && s.integrator != "RK4") {
    throw InputError(path, "simulation.integrator", "the analytic model integrates with RK4 only",
                     "RK4 with engine = \"analytic\"");
  }

  const std::string ckind = in.Choice("controller", "kind", {"hierarchical", "open_loop"});
  s.open_loop = ckind == "open_loop";
  ControllerConfig& c = s.controller;
  if (s.open_loop) {
    s.open_loop_delta = in.Number("controller", "delta", -s.params.delta_max, false,
                                  s.params.delta_max, "rad (rudder.delta_max)");
  } else {
    c.tether_relation = in.Choice("controller", "tether_relation", {"paper", "rod"}) == "paper"
                            ? ControllerConfig::TetherRelation::kPaper
                            : ControllerConfig::TetherRelation::kRod;
    c.feedforward = in.Choice("controller", "feedforward", {"design_model", "none"}) == "none"
                        ? ControllerConfig::Feedforward::kNone
                        : ControllerConfig::Feedforward::kDesignModel;
    // optional (default "paper"): the improved design model with the rudder's reaction
    if (in.Has("controller", "sail_force_model")) {
      c.sail_force_model =
          in.Choice("controller", "sail_force_model", {"paper", "rudder_reaction"}) == "paper"
              ? ControllerConfig::SailForceModel::kPaper
              : ControllerConfig::SailForceModel::kRudderReaction;
    }
    // gains must be positive for the closed loops (5), (11), (18) to be stable
    c.k_d1 = in.Number("controller", "k_d1", 0, true, 100, "1/s");
    c.k_p1 = in.Number("controller", "k_p1", 0, true, 100, "1/s^2");
    c.k_d2 = in.Number("controller", "k_d2", 0, true, 100, "1/s");
    c.k_p2 = in.Number("controller", "k_p2", 0, true, 100, "1/s^2");
    c.k_d3 = in.Number("controller", "k_d3", 0, true, 100, "1/s");
    c.k_p3 = in.Number("controller", "k_p3", 0, true, 100, "1/s^2");
  }
  s.sample_interval = in.Number("output", "sample_interval", 0, true, 1e6, "s");
  RequireWholeSteps(in, "output", "sample_interval", s.sample_interval, s.dt, 1);

  // closed loop: parameter values that leave one of the controller's laws undefined
  if (!s.open_loop) {
    const std::vector<ControllerProblem> problems =
        ControllerProblems(s.params, s.controller, s.trajectory, s.dt, s.initial);
    if (!problems.empty()) {
      const ControllerProblem& pr = problems.front();
      if (pr.source == ControllerProblem::Source::kParams) {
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
  return s;
}

}  // namespace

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

Scenario LoadScenario(const std::string& path) {
  return FromInput(TomlInput::FromFile(path), std::filesystem::path(path).parent_path().string());
}

}  // namespace stratosat
