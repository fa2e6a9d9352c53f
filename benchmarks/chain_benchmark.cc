// Step cost of the segmented tether against N (README "Flexible tether"; never asserted in tests):
// ./build/chain_benchmark [repeats]. For each N, the CPU time of the thread per step (medians of
// `repeats` runs, default 5) of the two engines stepped side by side in the same process, open
// loop (rudder at 0.01 rad) from the paper's tilted start, the paper's world, every load but the
// tether's drag, dt 0.1 s: MuJoCo's chain (mujoco/chain_sim.h, up to N = 80) and the analytic
// O(N) chain (analytic/analytic_chain.h), and the rigid EngineSim step as the scale. The last
// columns are the cost per segment and the ratio to the previous N.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "analytic/analytic_chain.h"
#include "env/environment.h"
#include "model/params.h"
#include "mujoco/chain_sim.h"
#include "mujoco/engine_sim.h"

namespace stratosat {
namespace {

double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

State Start() {
  State s;
  s.q << 0, 1000, -35000, 0.01, 0.01, 0;
  s.qd << 30, 0, 0, 0, 0, 0;
  return s;
}

template <class F>
double Median(int repeats, int steps, F&& step) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = ThreadSeconds();
    for (int k = 0; k < steps; ++k) step();
    t.push_back((ThreadSeconds() - t0) / steps);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int Main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const Params p = LoadParams(std::string(STRATOSAT_SOURCE_DIR) + "/models/params.toml");
  const double dt = 0.1;
  EngineSim rigid(p, dt);
  rigid.SetState(Start());
  rigid.SetDelta(0.01);
  const double t_rigid = Median(repeats, 2000, [&] { rigid.Step(); });
  std::printf("rigid EngineSim::Step: %.2f us\n\n", 1e6 * t_rigid);
  std::printf("%5s %14s %12s %14s %12s %14s\n", "N", "MuJoCo [us]", "x previous", "analytic [us]",
              "x previous", "analytic/N [us]");
  double prev_m = 0, prev_a = 0;
  for (int n : {1, 5, 10, 20, 40, 80, 160}) {
    ChainSpec spec;
    spec.segments = n;
    // N = 160's fastest transverse mode (2 sqrt(T / (m L)) = 18 rad/s) needs dt below 0.15 s / 1
    const double h = n > 80 ? 0.05 : dt;
    double t_m = 0;
    if (n <= 80) {
      ChainSim m(p, spec, h);
      m.SetStraightState(Start());
      m.SetDelta(0.01);
      t_m = Median(repeats, n > 20 ? 100 : 1000, [&] { m.Step(); });
    }
    AnalyticChain a(p, spec, h, Environment::Paper(p, Start()));
    a.SetStraightState(Start());
    const double t_a = Median(repeats, 2000, [&] { a.Step(0.01); });
    std::printf("%5d %14.1f %12s %14.1f %12s %14.3f\n", n, 1e6 * t_m,
                prev_m > 0 && t_m > 0 ? std::to_string(t_m / prev_m).substr(0, 5).c_str() : "-",
                1e6 * t_a, prev_a > 0 ? std::to_string(t_a / prev_a).substr(0, 5).c_str() : "-",
                1e6 * t_a / n);
    prev_m = t_m;
    prev_a = t_a;
  }
  return 0;
}

}  // namespace
}  // namespace stratosat

int main(int argc, char** argv) { return stratosat::Main(argc, argv); }
