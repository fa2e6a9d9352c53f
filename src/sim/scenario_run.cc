#include "sim/scenario_run.h"

#include <cmath>

#include "io/input_error.h"

namespace stratosat {

namespace {

// physical bounds of the model: beyond them the paper's assumptions (a taut tether hanging below
// the balloon, the sail in the stratosphere) no longer hold and the run is stopped
constexpr double kMaxTetherAngle = 1.2;   // [rad] |alpha|, |beta|
constexpr double kMaxAltitude = 60000.0;  // [m] balloon
constexpr double kMaxYawRate = 50.0;      // [rad/s] sail spinning

}  // namespace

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

}  // namespace stratosat
