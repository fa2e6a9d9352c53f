#include "scenario_run.h"

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "atomic_file.h"
#include "input_error.h"
#include "run_metrics.h"

namespace stratosat {

namespace {

// set by SIGINT / SIGTERM; a signal handler can only reach a global
volatile std::sig_atomic_t g_interrupt = 0;
void OnSignal(int) { g_interrupt = 1; }

// physical bounds of the model: beyond them the paper's assumptions (a taut tether hanging below
// the balloon, the sail in the stratosphere) no longer hold and the run is stopped
constexpr double kMaxTetherAngle = 1.2;   // [rad] |alpha|, |beta|
constexpr double kMaxAltitude = 60000.0;  // [m] balloon
constexpr double kMaxYawRate = 50.0;      // [rad/s] sail spinning

// one CSV row; every number in its shortest form that reads back to the same double
void WriteRow(std::ostream& out, const Sample& s) {
  const double v[25] = {s.t,           s.s.q[0],      s.s.q[1],      s.s.q[2],      s.s.q[3],
                        s.s.q[4],      s.s.q[5],      s.s.qd[0],     s.s.qd[1],     s.s.qd[2],
                        s.s.qd[3],     s.s.qd[4],     s.s.qd[5],     s.delta,       s.y_d,
                        s.beta_d,      s.psi_d,       s.aero.beta_S, s.aero.V_S,    s.aero.A_B[0],
                        s.aero.A_B[1], s.aero.A_S[0], s.aero.A_S[1], s.aero.A_R[0], s.aero.A_R[1]};
  char buf[25 * 32];
  char* p = buf;
  for (int i = 0; i < 25; ++i) {
    if (i > 0) *p++ = ',';
    if (std::isnan(v[i])) {
      *p++ = 'n', *p++ = 'a', *p++ = 'n';
    } else {
      p = std::to_chars(p, buf + sizeof buf, v[i]).ptr;
    }
  }
  *p++ = '\n';
  out.write(buf, p - buf);
}

}  // namespace

bool InterruptRequested() { return g_interrupt != 0; }

ScopedInterruptHandler::ScopedInterruptHandler() {
  g_interrupt = 0;
  old_int_ = std::signal(SIGINT, OnSignal);
  old_term_ = std::signal(SIGTERM, OnSignal);
}

ScopedInterruptHandler::~ScopedInterruptHandler() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

std::string TimeseriesHeader() {
  return "t_s,x_m,y_m,z_m,alpha_rad,beta_rad,psi_rad,xd_mps,yd_mps,zd_mps,alphad_radps,betad_radps,"
         "psid_radps,delta_rad,y_d_m,beta_d_rad,psi_d_rad,beta_S_rad,V_S_mps,A_B1_N,A_B2_N,A_S1_N,"
         "A_S2_N,A_R1_N,A_R2_N";
}

ScenarioRun::ScenarioRun(const Scenario& sc, const std::string& engine)
    : sc_(sc), engine_(engine.empty() ? sc.engine : engine), model_(sc.params) {
  if (engine_ != "mujoco" && engine_ != "analytic") {
    throw InputError("command line", "--engine", "unknown engine \"" + engine_ + "\"",
                     "mujoco, analytic");
  }
  if (engine_ == "analytic" && sc_.integrator != "RK4") {
    throw InputError(sc_.path, "simulation.integrator",
                     "the analytic model integrates with RK4 only",
                     "RK4 with engine = \"analytic\"");
  }
  if (sc_.open_loop) {
    policy_ = std::make_unique<ConstantRudder>(sc_.open_loop_delta);
  } else {
    auto c = std::make_unique<HierarchicalController>(sc_.params, sc_.controller, sc_.trajectory);
    ctrl_ = c.get();
    policy_ = std::move(c);
  }
  n_steps_ = std::lround(sc_.duration / sc_.dt);
  if (engine_ == "mujoco") {
    sim_ = std::make_unique<EngineSim>(sc_.params, sc_.dt, sc_.mjcf_path);
    mjModel* m = const_cast<mjModel*>(sim_->model());
    m->opt.integrator = sc_.integrator == "RK4" ? mjINT_RK4 : mjINT_EULER;
    sim_->SetState(sc_.initial);
    sim_->SetPolicy(policy_.get(), 1);
  } else {
    analytic_state_ = sc_.initial;
  }
}

double ScenarioRun::time() const { return static_cast<double>(step_) * sc_.dt; }

State ScenarioRun::state() const { return sim_ ? sim_->GetState() : analytic_state_; }

Sample ScenarioRun::Fill(double t, const State& s, double delta) const {
  Sample out;
  out.t = t;
  out.s = s;
  out.delta = delta;
  if (ctrl_) {
    out.y_d = ctrl_->last().y_d;
    out.beta_d = ctrl_->last().beta_d;
    out.psi_d = ctrl_->last().psi_d;
  }
  // the loads at the sample's state from its kinematics (the same law the engine applies; the
  // engine-vs-analytic tests show the two agree to rounding)
  out.aero = model_.Aero(s.q, s.qd, delta);
  return out;
}

Sample ScenarioRun::Step() {
  const double t = time();
  const State s = state();
  double delta;
  if (sim_) {
    sim_->Step();  // the policy runs inside mjcb_control at the step's first stage
    delta = sim_->Delta();
  } else {
    delta = policy_->Update(t, s);
    analytic_state_ = Rk4Step(model_, s, delta, sc_.dt);
  }
  ++step_;
  const Sample sample = Fill(t, s, delta);
  CheckHealth();
  return sample;
}

Sample ScenarioRun::FinalSample() {
  const State s = state();
  const double delta = policy_->Update(time(), s);
  return Fill(time(), s, delta);
}

void ScenarioRun::CheckHealth() const {
  const double t = time();
  const State s = state();
  const char* names[6] = {"x", "y", "z", "alpha", "beta", "psi"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(s.q[i])) throw DivergenceError(t, std::string(names[i]) + " is not finite");
    if (!std::isfinite(s.qd[i])) {
      throw DivergenceError(t, std::string(names[i]) + "' is not finite");
    }
  }
  if (sim_) {
    const mjData* d = const_cast<EngineSim*>(sim_.get())->data();
    for (int w = 0; w < mjNWARNING; ++w) {
      if (d->warning[w].number > 0) {
        throw DivergenceError(t, "MuJoCo warning " + std::to_string(w) + " (mjtWarning), info " +
                                     std::to_string(d->warning[w].lastinfo));
      }
    }
  }
  for (int i : {kAlpha, kBeta}) {
    if (std::fabs(s.q[i]) > kMaxTetherAngle) {
      throw DivergenceError(t, std::string(names[i]) + " = " + std::to_string(s.q[i]) +
                                   " rad left the model's range |angle| <= 1.2 rad");
    }
  }
  const double h = -s.q[kZ];
  if (h < 0 || h > kMaxAltitude) {
    throw DivergenceError(t, "altitude " + std::to_string(h) + " m left 0..60000 m");
  }
  if (std::fabs(s.qd[kPsi]) > kMaxYawRate) {
    throw DivergenceError(t, "psi' = " + std::to_string(s.qd[kPsi]) + " rad/s: the sail spins");
  }
}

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
  double fail_time = NAN;
  const auto t0 = std::chrono::steady_clock::now();
  int last_pct = -1;
  try {
    while (!run.done()) {
      if (g_interrupt) {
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
      metrics.Add(s);
      WriteRow(csv.stream(), s);
    }
  } catch (const DivergenceError& e) {
    status = "diverged";
    error = e.what();
    fail_time = e.time;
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
  r.summary["status"] = status;
  r.summary["completed"] = r.completed;
  if (!error.empty()) r.summary["error"] = error;
  if (!std::isnan(fail_time)) {
    r.summary["failure_time_s"] = fail_time;
    const State s = run.state();
    r.summary["failure_state"] = {{"q", {s.q[0], s.q[1], s.q[2], s.q[3], s.q[4], s.q[5]}},
                                  {"qd", {s.qd[0], s.qd[1], s.qd[2], s.qd[3], s.qd[4], s.qd[5]}}};
  }
  r.summary["wall_time_s"] = wall;
  r.summary["real_time_factor"] = wall > 0 ? run.time() / wall : 0.0;
  // the rows so far stay in the CSV whatever the outcome; summary.json says how the run ended
  csv.Commit();
  AtomicFile js(out.out_dir + "/summary.json");
  js.stream() << r.summary.dump(2) << '\n';
  js.Commit();
  return r;
}

}  // namespace stratosat
