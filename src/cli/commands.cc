#include "cli/commands.h"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "io/atomic_file.h"
#include "io/scenario.h"
#include "model/params.h"
#include "mujoco/mjcf_builder.h"
#include "render/render_run.h"
#include "sim/interrupt.h"
#include "sim/run_scenario.h"
#include "sim/scenario_run.h"
#include "validation/validation.h"

namespace stratosat {

nlohmann::json ValidationFigures(const std::string& params_path) {
  const auto t0 = std::chrono::steady_clock::now();
  const Params p = LoadParams(params_path);
  // 100 seeded random states per set (the foundation issue asks for >= 100)
  const PointwiseErrors wide = ComparePointwise(p, 100, 0.5, 1);
  const PointwiseErrors op = ComparePointwise(p, 100, 0.02, 2);
  // 2000 s open loop, delta = 0.01 rad, from the paper's state tilted by 0.01 rad, RK4 at 0.1 s
  const TrajectoryErrors ol = CompareOpenLoop(p, TiltedStart(), 0.01, 2000.0, 0.1);
  const PendulumResult pend = PendulumPeriod(p, 1e-4, 2000.0, 0.1);
  const ConservationResult cons = Conservation(p, 2000.0, 0.1);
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
  j["energy_drift_rel"] = cons.energy_drift_rel;
  j["com_altitude_drift_m"] = cons.com_altitude_drift_m;
  j["balloon_altitude_excursion_m"] = cons.balloon_altitude_excursion_m;
  j["wall_time_s"] = wall;
  return j;
}

int RunValidate(const ValidateOptions& o) {
  const nlohmann::json j = ValidationFigures(o.params);
  if (!o.out.empty()) {
    AtomicFile f(o.out);
    f.stream() << j.dump(2) << "\n";
    f.Commit();
  }
  std::cout << j.dump(2) << std::endl;
  return 0;
}

int RunScenarioCommand(const RunOptions& o) {
  const Scenario sc = LoadScenario(o.scenario);
  RunOutput out;
  out.out_dir = o.out.empty() ? "out/" + sc.name : o.out;
  out.progress = o.progress;
  const RunResult r = RunScenario(sc, o.engine, out);
  std::cout << r.summary.dump(2) << std::endl;
  std::cerr << "wrote " << out.out_dir << "/timeseries.csv and " << out.out_dir
            << "/summary.json\n";
  if (r.completed) return 0;
  std::cerr << "error: " << r.summary.value("error", std::string("run did not complete")) << "\n";
  return r.summary["status"] == "interrupted" ? 4 : 3;
}

int RunRenderCommand(const RenderCommandOptions& o) {
  const Scenario sc = LoadScenario(o.scenario);
  RenderOptions ro;
  ParseSize(o.size, &ro.width, &ro.height);
  ro.fps = o.fps;
  // the whole run in about 40 s of video unless a speed is given
  ro.speed = o.speed > 0 ? o.speed : std::max(sc.duration / 40.0, 1e-3);
  ro.out = o.out.empty() ? "out/" + sc.name + "/video.mp4" : o.out;
  ro.progress = o.progress;
  ro.style.title = sc.name;
  ScenarioRun run(sc, "mujoco");
  const Trajectory& traj = sc.trajectory;
  const bool closed = !sc.open_loop;
  auto advance = [&](EngineSim&, double t) {
    while (!run.done() && run.time() < t - 0.5 * sc.dt) {
      if (InterruptRequested()) throw DivergenceError(run.time(), "interrupted by a signal");
      run.Step();
    }
  };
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
  ScopedInterruptHandler interrupt_handler;
  try {
    const RenderStats st = RenderRun(*run.engine(), advance, overlay, sc.duration, ro);
    std::cerr << "wrote " << ro.out << " (" << st.frames << " frames at " << ro.width << "x"
              << ro.height << ", " << st.wall_s << " s: simulate " << st.simulate_s << " s, render "
              << st.render_s << " s, encode " << st.encode_s << " s)\n";
  } catch (const SimulationFailure& e) {  // diverged, controller failed, or interrupted
    std::cerr << "error: " << e.what() << " (no video written)\n";
    return InterruptRequested() ? 4 : 3;
  }
  return 0;
}

int RunExport(const ExportOptions& o) {
  const Params p = LoadParams(o.params);
  const std::string xml = BuildMjcf(p);
  if (o.out.empty()) {
    std::cout << xml;
  } else {
    AtomicFile f(o.out);
    f.stream() << xml;
    f.Commit();
  }
  return 0;
}

}  // namespace stratosat
