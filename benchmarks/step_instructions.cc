// Instruction counts of the step, for a load-independent ratio (wall-clock ratios drift on a shared
// machine). Run under callgrind and read the inclusive counts of the three Run* functions:
//   valgrind --tool=callgrind --callgrind-out-file=cg.out ./build/step_instructions
//   callgrind_annotate --inclusive=yes cg.out | grep -E "RunBare|RunLoads|RunControlled"
// Each steps 3000 times: MuJoCo alone (no callbacks installed), with the force callbacks (constant
// delta), and with the callbacks and the hierarchical controller.
#include <string>

#include "control/hierarchical_controller.h"
#include "io/scenario.h"
#include "mujoco/engine_sim.h"

namespace {

constexpr int kSteps = 3000;
volatile int g_which = 0;  // distinct stores keep the compiler from merging the identical loops

__attribute__((noinline)) void RunBare(mjModel* m, mjData* d) {
  for (int k = 0; k < kSteps; ++k) mj_step(m, d);
}
__attribute__((noinline)) void RunLoads(stratosat::EngineSim& s) {
  g_which = 1;
  for (int k = 0; k < kSteps; ++k) s.Step();
}
__attribute__((noinline)) void RunControlled(stratosat::EngineSim& s) {
  g_which = 2;
  for (int k = 0; k < kSteps; ++k) s.Step();
}

}  // namespace

int main() {
  using namespace stratosat;
  const Scenario sc =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/paper_orbit_change.toml");
  mjModel* m;
  {
    EngineSim sim(sc.params, sc.dt);  // destroyed before RunBare: the callbacks are null then
    m = mj_copyModel(nullptr, sim.model());
  }
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, 0);
  mj_forward(m, d);
  RunBare(m, d);
  {
    EngineSim s(sc.params, sc.dt);
    s.SetState(sc.initial, 4000);
    s.SetDelta(-0.09);
    RunLoads(s);
  }
  {
    EngineSim s(sc.params, sc.dt);
    HierarchicalController c(sc.params, sc.controller, sc.trajectory);
    s.SetState(sc.initial, 4000);
    s.SetPolicy(&c);
    RunControlled(s);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
