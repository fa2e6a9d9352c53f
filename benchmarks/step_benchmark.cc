// Speed of the simulation (Google Benchmark; ./build/step_benchmark --benchmark_repetitions=5;
// never asserted in tests):
//   BareStep         mj_step of the same MJCF with no callbacks installed (MuJoCo alone)
//   LoadsStep        EngineSim::Step with the force callbacks, constant delta
//   ControlledStep   EngineSim::Step with the callbacks and the hierarchical controller
//   ControllerUpdate one HierarchicalController::Update
//   AnalyticStep     the analytic model's RK4 step with the controller
//   PaperScenario    the whole 10000 s scenario through RunScenario (CSV and summary included)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "analytic/lagrange_model.h"
#include "control/hierarchical_controller.h"
#include "io/scenario.h"
#include "mujoco/engine_sim.h"
#include "sim/interrupt.h"
#include "sim/run_scenario.h"
#include "sim/scenario_run.h"

namespace stratosat {
namespace {

const Scenario& Paper() {
  static const Scenario sc =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/paper_orbit_change.toml");
  return sc;
}

// steps from the paper's initial state; restarts every 20000 steps so the state stays typical
template <class StepFn, class ResetFn>
void Loop(benchmark::State& state, StepFn step, ResetFn reset) {
  long k = 0;
  for (auto _ : state) {
    if (k++ % 20000 == 0) {
      state.PauseTiming();
      reset();
      state.ResumeTiming();
    }
    step();
  }
}

void BareStep(benchmark::State& state) {
  // copy the compiled model, then destroy the EngineSim so MuJoCo's callbacks are null
  mjModel* m;
  {
    EngineSim sim(Paper().params, Paper().dt);
    m = mj_copyModel(nullptr, sim.model());
  }
  mjData* d = mj_makeData(m);
  Loop(
      state, [&] { mj_step(m, d); },
      [&] {
        mj_resetDataKeyframe(m, d, 0);
        mj_forward(m, d);
      });
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BareStep);

void LoadsStep(benchmark::State& state) {
  EngineSim sim(Paper().params, Paper().dt);
  sim.SetDelta(-0.09);
  Loop(
      state, [&] { sim.Step(); }, [&] { sim.SetState(Paper().initial); });
}
BENCHMARK(LoadsStep);

void ControlledStep(benchmark::State& state) {
  const Scenario& sc = Paper();
  EngineSim sim(sc.params, sc.dt);
  HierarchicalController ctrl(sc.params, sc.controller, sc.trajectory);
  sim.SetPolicy(&ctrl);
  Loop(
      state, [&] { sim.Step(); }, [&] { sim.SetState(sc.initial, 4000.0); });
}
BENCHMARK(ControlledStep);

void ControllerUpdate(benchmark::State& state) {
  const Scenario& sc = Paper();
  HierarchicalController ctrl(sc.params, sc.controller, sc.trajectory);
  State s = sc.initial;
  s.q[kY] = 600;
  s.qd[kY] = -0.48;
  double t = 4800;
  for (auto _ : state) benchmark::DoNotOptimize(ctrl.Update(t += 1e-9, s));
}
BENCHMARK(ControllerUpdate);

void AnalyticStep(benchmark::State& state) {
  const Scenario& sc = Paper();
  LagrangeModel model(sc.params);
  HierarchicalController ctrl(sc.params, sc.controller, sc.trajectory);
  State s = sc.initial;
  double t = 4000;
  Loop(
      state,
      [&] {
        const double delta = ctrl.Update(t, s);
        s = Rk4Step(model, s, delta, sc.dt);
        t += sc.dt;
      },
      [&] {
        s = sc.initial;
        t = 4000;
      });
}
BENCHMARK(AnalyticStep);

void PaperScenario(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() / "stratosat_bench").string();
  RunOutput out;
  out.out_dir = dir;
  out.progress = false;
  out.overwrite = true;  // the folder of an earlier benchmark run
  for (auto _ : state) {
    const RunResult r = RunScenario(Paper(), "mujoco", out);
    state.counters["real_time_factor"] = r.summary["real_time_factor"].get<double>();
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(PaperScenario)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace stratosat

BENCHMARK_MAIN();
