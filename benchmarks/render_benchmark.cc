// Frame rate of the headless renderer at 1280x720 (Google Benchmark; wall-clock time, since the
// rasterizer's worker threads and the ffmpeg process do much of the work outside this thread).
//
//   render_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_RenderReadback:        FrameRenderer::Render (4 views, overlay) + glReadPixels + row flip
// BM_RenderReadbackEncode:  the same + the frame piped to ffmpeg (libx264, veryfast) into a temp
//                           file; the encoder's final flush is included (manual timing)
// Each frame advances the open-loop simulation by 250 s / 30 = 8.3 s (83 steps of 0.1 s, not
// timed), as the default video does. The "fps" counter is frames per wall-clock second.
#include <benchmark/benchmark.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "model/params.h"
#include "mujoco/engine_sim.h"
#include "render/frame_renderer.h"
#include "render/video_encoder.h"

namespace stratosat {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kStepsPerFrame = 83;  // 250 s of simulation per video second at 30 fps, dt = 0.1 s

struct Setup {
  Setup() : sim(LoadParams(std::string(STRATOSAT_MODELS_DIR) + "/params.toml"), 0.1) {
    State s;
    s.q << 0.0, 1000.0, -35000.0, 0.01, 0.01, 0.0;
    s.qd << 30.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    sim.SetState(s);
    sim.SetDelta(0.01);
  }
  Overlay Next() {
    for (int k = 0; k < kStepsPerFrame; ++k) sim.Step();
    Overlay o;
    const State s = sim.GetState();
    o.t = sim.time();
    o.y = s.q[kY];
    o.delta = sim.Delta();
    o.psi = s.q[kPsi];
    return o;
  }
  EngineSim sim;
};

void BM_RenderReadback(benchmark::State& state) {
  Setup setup;
  FrameRenderer r(setup.sim.model(), kWidth, kHeight);
  std::vector<unsigned char> rgb;
  r.Render(setup.sim.data(), setup.Next(), rgb);  // warm-up: shader compilation
  for (auto _ : state) {
    state.PauseTiming();
    const Overlay o = setup.Next();
    state.ResumeTiming();
    r.Render(setup.sim.data(), o, rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(150);

void BM_RenderReadbackEncode(benchmark::State& state) {
  Setup setup;
  FrameRenderer r(setup.sim.model(), kWidth, kHeight);
  std::vector<unsigned char> rgb;
  r.Render(setup.sim.data(), setup.Next(), rgb);  // warm-up: shader compilation
  std::string dir_pattern =
      (std::filesystem::temp_directory_path() / "render_bench_XXXXXX").string();
  const char* dir = mkdtemp(dir_pattern.data());
  if (!dir) {
    state.SkipWithError("could not create a temporary folder");
    return;
  }
  const std::string out = std::string(dir) + "/bench.mp4";
  {
    // manual timing, so that ffmpeg's final flush (Close) counts in the last iteration
    using Clock = std::chrono::steady_clock;
    VideoEncoder enc(out, kWidth, kHeight, 30);
    int64_t i = 0;
    for (auto _ : state) {
      const Overlay o = setup.Next();
      const auto t0 = Clock::now();
      r.Render(setup.sim.data(), o, rgb);
      enc.WriteFrame(rgb.data());
      if (++i == state.max_iterations) enc.Close();
      state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    enc.Close();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RenderReadbackEncode)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(150);

}  // namespace
}  // namespace stratosat

BENCHMARK_MAIN();
