#include "sim/scenario_run.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/input_error.h"
#include "io/number_text.h"
#include "io/scenario_mission.h"
#include "mujoco/mjcf_check.h"
#include "mujoco/warning_text.h"

namespace stratosat {

namespace {

// physical bounds of the model: beyond them the paper's assumptions (a taut tether hanging below
// the balloon, the sail in the stratosphere) no longer hold and the run is stopped
constexpr double kMaxTetherAngle = 1.2;   // [rad] |alpha|, |beta|
constexpr double kMaxAltitude = 60000.0;  // [m] balloon
constexpr double kMaxYawRate = 50.0;      // [rad/s] sail spinning

const char* kStartAccepted = "a start inside the atmosphere's range and the wind data";

// the scenario's Environment; its refusal of the start (a Scenario built in code: the loader
// checks the start) as the InputError of a bad scenario
std::shared_ptr<Environment> RunEnvironment(const Scenario& sc,
                                            std::shared_ptr<const MovingFrame> frame) {
  try {
    return MakeEnvironment(sc, std::move(frame));
  } catch (const std::out_of_range& e) {  // the standard atmosphere at the start
    throw InputError(sc.path, "initial",
                     std::string("the environment refuses the initial state: ") + e.what(),
                     kStartAccepted);
  } catch (const std::invalid_argument& e) {  // superpressure with the paper atmosphere
    throw InputError(sc.path, "environment", e.what());
  }
}

}  // namespace

ScenarioRun::ScenarioRun(const Scenario& sc, const std::string& engine)
    : sc_(sc),
      engine_(engine.empty() ? sc.engine : engine),
      frame_(sc.mission.enabled ? MakeMissionFrame(sc) : nullptr),
      env_(RunEnvironment(sc, frame_)),
      air_(std::make_shared<EnvironmentGuard>(env_)),
      plant_(sc.params, air_, sc.tether_drag) {
  if (engine_ != "mujoco" && engine_ != "analytic") {
    throw InputError("command line", "--engine", "unknown engine \"" + engine_ + "\"",
                     "mujoco, analytic");
  }
  if (engine_ == "analytic" && sc_.integrator != "RK4") {
    throw InputError(sc_.path, "simulation.integrator",
                     "the analytic model integrates with RK4 only",
                     "RK4 with engine = \"analytic\"");
  }
  // the scenario loader checks this too; a Scenario built in code is held to the same grid
  n_steps_ = WholeStepCount(sc_.duration, sc_.dt);
  if (n_steps_ < 0 || static_cast<double>(n_steps_) > kMaxSteps) {
    throw InputError(
        sc_.path, "simulation.duration",
        NumberText(sc_.duration) +
            " s is not a whole number of at most 1e9 steps of dt = " + NumberText(sc_.dt) + " s",
        "a whole multiple of simulation.dt");
  }
  // the air at the initial state, as both engines first look it up (the scenario loader checks
  // the start; a Scenario built in code is held to the same)
  try {
    plant_.SurroundingsAt(0.0, sc_.initial.q);
  } catch (const OutsideEnvironmentError& e) {
    throw InputError(sc_.path, "initial",
                     std::string("the environment refuses the initial state: ") + e.what(),
                     kStartAccepted);
  }
  step_modes_ = ScenarioStepModes(sc_, *env_);
  step_warnings_ = StepWarnings(step_modes_, sc_.dt);
  if (sc_.open_loop) {
    policy_ = std::make_unique<ConstantRudder>(sc_.open_loop_delta);
  } else {
    auto c = std::make_unique<HierarchicalController>(
        sc_.design_params ? *sc_.design_params : sc_.params, sc_.controller, sc_.trajectory);
    c->set_truth(air_.get());
    ctrl_ = c.get();
    policy_ = std::move(c);
  }
  recorder_.inner = policy_.get();
  if (engine_ == "mujoco" && sc_.tether_model.segmented) {
    // the segmented tether (mujoco/chain_sim.h): the same world, the chord observed
    ChainSpec spec;
    spec.segments = sc_.tether_model.segments;
    spec.EA = sc_.tether_model.EA;
    spec.stretch_damping_ratio = sc_.tether_model.stretch_damping_ratio;
    chain_ = std::make_unique<ChainSim>(sc_.params, spec, sc_.dt);
    chain_->SetAir(air_);
    chain_->SetLoads(sc_.tether_drag.enabled ? kChainAllLoads
                                             : (kChainAllLoads & ~kChainTetherDrag));
    chain_->SetStraightState(sc_.initial);
    chain_->SetPolicy(&recorder_, 1);
  } else if (sc_.tether_model.segmented) {
    // the segmented tether's analytic engine (analytic/analytic_chain.h): O(N)
    ChainSpec spec;
    spec.segments = sc_.tether_model.segments;
    spec.EA = sc_.tether_model.EA;
    spec.stretch_damping_ratio = sc_.tether_model.stretch_damping_ratio;
    achain_ = std::make_unique<AnalyticChain>(sc_.params, spec, sc_.dt, air_);
    achain_->SetLoads(sc_.tether_drag.enabled ? kChainAllLoads
                                              : (kChainAllLoads & ~kChainTetherDrag));
    achain_->SetStraightState(sc_.initial);
  } else if (engine_ == "mujoco") {
    sim_ = std::make_unique<EngineSim>(sc_.params, sc_.dt, sc_.mjcf_path);
    sim_->SetIntegrator(sc_.integrator == "RK4" ? mjINT_RK4 : mjINT_EULER);
    sim_->SetAir(air_, sc_.tether_drag);
    try {
      sim_->SetState(sc_.initial);                // evaluates the loads at the initial state
    } catch (const OutsideEnvironmentError& e) {  // a tether drag point
      throw InputError(sc_.path, "initial",
                       std::string("the environment refuses the initial state: ") + e.what(),
                       kStartAccepted);
    }
    sim_->SetPolicy(&recorder_, 1);
  } else {
    // the analytic model does not run the user's MJCF, but a scenario is valid or not whatever
    // the engine: a [scenario] mjcf that does not match the parameters is refused here too
    if (!sc_.mjcf_path.empty()) CheckMjcfFile(sc_.mjcf_path, sc_.params);
    analytic_state_ = sc_.initial;
  }
}

double ScenarioRun::time() const { return static_cast<double>(step_) * sc_.dt; }

std::vector<Vec3> ScenarioRun::ChainNodes() {
  if (chain_) return chain_->NodePositions();
  if (achain_) return achain_->NodePositions();
  return {};
}

State ScenarioRun::state() const {
  if (chain_) return chain_->Observe();
  if (achain_) return ChordObservation(achain_->Kinematics());
  return sim_ ? sim_->GetState() : analytic_state_;
}

Sample ScenarioRun::StateSample(double t, const State& s, double delta) const {
  Sample out;
  out.t = t;
  out.s = s;
  out.delta = delta;
  if (ctrl_) {
    out.y_d = ctrl_->last().y_d;
    out.beta_d = ctrl_->last().beta_d;
    out.psi_d = ctrl_->last().psi_d;
  }
  if (frame_) {
    // the frame's anchor is the balloon at t: a step moves it at its end, after its sample
    out.latitude_deg = frame_->anchor().latitude_deg;
    out.longitude_deg = frame_->anchor().longitude_deg;
    out.target_latitude_deg = TargetLatitude(sc_.trajectory.Eval(t)[0]);
  }
  return out;
}

Sample ScenarioRun::Fill(double t, const State& s, double delta) const {
  Sample out = StateSample(t, s, delta);
  if (chain_ || achain_) {
    // the segmented tether: its own loads at its own kinematics (the chord state is not the
    // rigid model's: the sail's velocity is not v_B + l e')
    // at the step's start (Step: the first stage's report) or at the current state
    const ChainReport r = chain_ ? (chain_->StepStartReport().t == t && chain_->time() != t
                                        ? chain_->StepStartReport()
                                        : chain_->Report())
                                 : (achain_->StepStartReport().t == t && achain_->time() != t
                                        ? achain_->StepStartReport()
                                        : achain_->Report());
    out.air = r.air;
    out.aero = r.aero;
    const Vec3& F = r.tether_drag;
    out.tether_drag_N = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
    out.chain = true;
    out.sail_P = r.sail_P;
    out.top_tension_N = r.top_tension;
    return out;
  }
  // the air and the loads at the sample's state from its kinematics (the same laws the engine
  // applies; the engine-vs-analytic tests show the two agree to rounding)
  out.air = plant_.SurroundingsAt(t, s.q);
  out.aero = plant_.model().Aero(s.q, s.qd, delta, out.air);
  const Vec3 F = plant_.TetherDragTotal(t, s.q, s.qd);
  out.tether_drag_N = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
  return out;
}

Sample ScenarioRun::FillOrWithoutAir(double t, const State& s, double delta) const {
  try {
    return Fill(t, s, delta);
  } catch (const OutsideEnvironmentError&) {
    Sample out = StateSample(t, s, delta);
    out.aero.a = out.aero.b = out.aero.V_S = out.aero.Q_S = out.aero.beta_S = NAN;
    out.aero.A_R1 = out.aero.A_R2 = NAN;
    out.aero.A_B = out.aero.A_S = out.aero.A_R = {NAN, NAN, NAN};
    out.air.rho_B = out.air.rho_S = out.air.g_B = out.air.g_T = out.air.g_S = out.air.B = NAN;
    out.air.wind_B = out.air.wind_S = {NAN, NAN, NAN};
    out.tether_drag_N = NAN;
    return out;
  }
}

void ScenarioRun::OutsideEnvironment(const OutsideEnvironmentError& e, double t, const State& s,
                                     double delta) const {
  RunFailure f;
  f.last_finite_time = t;
  f.last_finite_state = s;
  f.has_last_sample = true;
  f.last_sample = FillOrWithoutAir(t, s, delta);
  if (!e.finite) {
    // a stage of the step at a point that is no longer a number: the step blew up
    f.status = "diverged";
    f.time = static_cast<double>(step_ + 1) * sc_.dt;  // the end of the failing step
    f.cause = std::string("the state became non-finite within the step: ") + e.what();
    throw DivergenceError(f);
  }
  f.status = "outside_environment";
  f.time = e.t;
  f.cause = e.what();
  throw SimulationFailure(f);
}

double ScenarioRun::AppliedDelta() const {
  if (chain_) return chain_->Delta();
  if (achain_) return achain_->Delta();
  if (!sim_) return recorder_.last;
  // the engine's clamp of ctrl to the actuator's range (RudderDeflection), of the command itself:
  // after a bad number MuJoCo's reset has zeroed ctrl
  const mjModel* m = sim_->model();
  const int a = sim_->index().actuator_rudder;
  return mju_clip(recorder_.last, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
}

Sample ScenarioRun::Step() {
  const double t = time();
  const State s = state();  // finite: the initial state is checked, and so is every step's result
  double delta;
  try {
    if (chain_) {
      chain_->Step();  // the policy runs at the step's first stage
      delta = chain_->Delta();
    } else if (achain_) {
      achain_->Step(recorder_.Update(t, s));
      delta = achain_->Delta();
    } else if (sim_) {
      sim_->Step();  // the policy runs inside mjcb_control at the step's first stage
      delta = sim_->Delta();
    } else {
      delta = recorder_.Update(t, s);
      analytic_state_ = Rk4Step(plant_, t, s, delta, sc_.dt);
    }
  } catch (const ControllerError& e) {
    ControllerFailed(e, t, s);
  } catch (const OutsideEnvironmentError& e) {
    // a lookup of the controller, a load or a drag point the environment refused; MuJoCo's state
    // is back at s (EngineSim::Step), the analytic state was not replaced
    OutsideEnvironment(e, t, s, sim_ ? AppliedDelta() : recorder_.last);
  } catch (const std::exception&) {
    // an engine error after MuJoCo reset mjData on a bad number (the reset also detaches the
    // callbacks' context): the warning is the cause, reported as a divergence
    if (sim_ && !RaisedWarnings(sim_->model(), sim_->data()).empty()) {
      CheckHealth(t, s, FillOrWithoutAir(t, s, AppliedDelta()));
    }
    throw;
  }
  Sample sample;
  try {
    sample = Fill(t, s, delta);  // the step's first stage looked up the same points
  } catch (const OutsideEnvironmentError& e) {
    OutsideEnvironment(e, t, s, delta);
  }
  CheckHealth(t, s, sample);
  ++step_;
  if (frame_) {
    const State n = state();
    frame_->MoveTo(n.q[kX], n.q[kY], AltitudeFromPaperZ(n.q[kZ]));
    if (!frame_->InsideLatitudes()) {
      RunFailure f;
      f.status = "outside_environment";
      f.time = time();
      f.cause = "the balloon reached latitude " + NumberText(frame_->anchor().latitude_deg) +
                " deg, beyond +-89 deg, where the mission's moving frame ends";
      f.last_finite_time = t;
      f.last_finite_state = s;
      f.has_last_sample = true;
      f.last_sample = sample;
      throw SimulationFailure(f);
    }
  }
  return sample;
}

double ScenarioRun::TargetLatitude(double y_d) const {
  if (!(y_d == cached_y_d_)) {
    cached_y_d_ = y_d;
    cached_target_deg_ = frame_->LatitudeAtY(y_d);
  }
  return cached_target_deg_;
}

Sample ScenarioRun::FinalSample() {
  const State s = state();
  double delta = NAN;
  try {
    delta = recorder_.Update(time(), s);
    return Fill(time(), s, delta);
  } catch (const ControllerError& e) {
    ControllerFailed(e, time(), s);
  } catch (const OutsideEnvironmentError& e) {
    // the end state, never looked up by the last step's stages, is outside
    OutsideEnvironment(e, time(), s, delta);
  }
}

void ScenarioRun::ControllerFailed(const ControllerError& e, double t, const State& s) const {
  RunFailure f;
  f.status = "controller_failed";
  f.cause = e.what();
  f.time = e.t;
  f.last_finite_time = t;
  f.last_finite_state = s;
  f.has_last_sample = true;
  f.last_sample = FillOrWithoutAir(t, s, NAN);  // no command: the references so far, NaN after
  f.controller_level = e.level;
  f.controller_quantity = e.quantity;
  throw SimulationFailure(f);
}

void ScenarioRun::CheckHealth(double t0, const State& s0, const Sample& row) const {
  RunFailure f;
  f.status = "diverged";
  f.time = static_cast<double>(step_ + 1) * sc_.dt;  // the end of the failing step
  f.last_finite_time = t0;
  f.last_finite_state = s0;
  f.has_last_sample = true;
  f.last_sample = row;
  const State s = state();
  const char* names[6] = {"x", "y", "z", "alpha", "beta", "psi"};

  // MuJoCo's warnings first: after a bad number MuJoCo has reset mjData, so its (finite) state is
  // not the simulation's and the warning is the only record of what happened
  if (sim_) {
    f.mujoco_warnings = RaisedWarnings(sim_->model(), sim_->data());
    if (!f.mujoco_warnings.empty()) {
      f.last_sample.delta = AppliedDelta();
      try {
        f.last_sample.aero =
            plant_.model().Aero(s0.q, s0.qd, f.last_sample.delta, plant_.SurroundingsAt(t0, s0.q));
      } catch (const OutsideEnvironmentError&) {
        // the sample's loads stay as they were filled (NaN when the air was refused there too)
      }
      f.cause = "MuJoCo warning " + f.mujoco_warnings.front().Text();
      for (size_t i = 1; i < f.mujoco_warnings.size(); ++i) {
        f.cause += "; and " + f.mujoco_warnings[i].Text();
      }
      // MuJoCo's own words, caught by our warning handler (mujoco/mujoco_messages.h)
      if (!sim_->last_warning().empty()) f.cause += " (MuJoCo: \"" + sim_->last_warning() + "\")";
      throw DivergenceError(f);
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(s.q[i])) f.cause = std::string(names[i]) + " is not finite";
    if (f.cause.empty() && !std::isfinite(s.qd[i])) {
      f.cause = std::string(names[i]) + "' is not finite";
    }
    if (!f.cause.empty()) throw DivergenceError(f);
  }
  // a finite state out of the model's range: the integrator's own result, reported as well
  f.rejected_state = s;
  f.has_rejected_state = true;
  for (int i : {kAlpha, kBeta}) {
    if (std::fabs(s.q[i]) > kMaxTetherAngle) {
      f.cause = std::string(names[i]) + " = " + NumberText(s.q[i]) +
                " rad left the model's range |angle| <= 1.2 rad";
      throw DivergenceError(f);
    }
  }
  const double h = -s.q[kZ];
  if (h < 0 || h > kMaxAltitude) {
    f.cause = "altitude " + NumberText(h) + " m left 0..60000 m";
    throw DivergenceError(f);
  }
  if (std::fabs(s.qd[kPsi]) > kMaxYawRate) {
    f.cause = "psi' = " + NumberText(s.qd[kPsi]) + " rad/s: the sail spins";
    throw DivergenceError(f);
  }
}

}  // namespace stratosat
