// Frames of a scenario's video, rendered without encoding: for comparing renderers (picture and
// cost) and for profiling the renderer alone. A segmented tether's scenario is drawn as
// `stratosat render` draws it (render/chain_display.h), and so are the analytic engines' states
// (--engine analytic: render/analytic_display.h).
//
//   render_frames SCENARIO [--size 1280x720] [--frames N] [--dump DIR] [--at K,K,...]
//                 [--profile FIRST] [--raw FILE] [--engine mujoco|analytic]
//
// Renders the first N frames (default: all) of the video `stratosat render SCENARIO` makes, at the
// same times and with the same overlay (the default speed: the whole run in 40 s at 30 fps), and
// writes frames K,... as DIR/frame_K.rgb (raw RGB rows from the top; `ffmpeg -f rawvideo -pix_fmt
// rgb24 -s 1280x720 -i frame_K.rgb frame_K.png` makes a PNG); --raw FILE writes all of them into one
// file (an encoder's input: `ffmpeg -f rawvideo -pix_fmt rgb24 -s 1280x720 -r 30 -i FILE ...`). Prints the render time and CPU time
// per frame. Under callgrind, --profile FIRST counts instructions only inside Render() of frames
// FIRST and later (the first frames compile the rasterizer's shaders), and LP_NUM_THREADS=0 keeps
// the rasterizer in the calling thread, so the count is the whole cost of those frames:
//   LP_NUM_THREADS=0 valgrind --tool=callgrind --smc-check=all --collect-atstart=no
//       ./build/render_frames scenarios/paper_orbit_change.toml --frames 8 --profile 3
//   (one line; the total Ir over the 5 frames is printed by callgrind_annotate)
#include <sys/resource.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/scenario.h"
#include "render/analytic_display.h"
#include "render/chain_display.h"
#include "render/frame_renderer.h"
#include "render/render_run.h"
#include "sim/scenario_run.h"

namespace {

double CpuSeconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int Usage() {
  std::fprintf(stderr,
               "usage: render_frames SCENARIO [--size WxH] [--frames N] [--dump DIR] [--at K,...] "
               "[--engine mujoco|analytic]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace stratosat;
  if (argc < 2) return Usage();
  std::string size = "1280x720", dump, raw_path, engine;
  long limit = -1, profile_from = -1;
  std::set<long> at;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return Usage();
    const std::string v = argv[++i];
    if (a == "--size") {
      size = v;
    } else if (a == "--frames") {
      limit = std::atol(v.c_str());
    } else if (a == "--profile") {
      profile_from = std::atol(v.c_str());
    } else if (a == "--raw") {
      raw_path = v;
    } else if (a == "--engine") {
      engine = v;
    } else if (a == "--dump") {
      dump = v;
    } else if (a == "--at") {
      std::stringstream s(v);
      for (std::string k; std::getline(s, k, ',');) at.insert(std::atol(k.c_str()));
    } else {
      return Usage();
    }
  }
  try {
    const Scenario sc = LoadScenario(argv[1]);
    RenderOptions ro;
    ParseSize(size, &ro.width, &ro.height);
    ro.speed = std::max(sc.duration / 40.0, 1e-3);  // as `stratosat render` without --speed
    ro.style.title = sc.name;
    const int n_all = VideoFrameCount(sc.duration, ro);
    const int n = limit >= 0 ? static_cast<int>(std::min<long>(limit, n_all)) : n_all;
    ScenarioRun run(sc, engine);
    FrameStyle style = ro.style;
    style.wind_balloon = sc.params.V35;
    style.wind_sail = sc.params.V20;
    // a segmented tether: its state drawn in its display model, and the analytic engines' in the
    // MuJoCo engine's models, as `stratosat render` draws them
    std::function<double(double)> y_d;
    if (!sc.open_loop) y_d = [&sc](double t) { return sc.trajectory.Eval(t)[0]; };
    double last_delta = 0;  // the rigid analytic model's deflection of the last step
    auto step_to = [&](double t) {
      while (!run.done() && run.time() < t - 0.5 * sc.dt) last_delta = run.Step().delta;
    };
    ModelPtr display;
    std::unique_ptr<AnalyticChainDisplay> achain_display;
    std::unique_ptr<RigidDisplay> rigid_display;
    RenderSource chain;
    if (run.chain()) {
      display = ChainDisplayModel(sc.params, run.chain()->spec(), run.chain()->model());
      chain = ChainRenderSource(*run.chain(), display.get(), step_to, y_d);
    } else if (run.analytic_chain()) {
      ChainSpec spec;
      spec.segments = sc.tether_model.segments;
      achain_display = std::make_unique<AnalyticChainDisplay>(sc.params, spec);
      chain = AnalyticChainRenderSource(*run.analytic_chain(), *achain_display, step_to, y_d);
    } else if (!run.engine()) {
      rigid_display = std::make_unique<RigidDisplay>(sc.params, sc.mjcf_path);
      chain = PaperStateRenderSource(
          *rigid_display, [&run] { return run.time(); }, [&run] { return run.state(); },
          [&last_delta] { return last_delta; }, step_to, y_d);
    }
    FrameRenderer renderer(chain.model ? chain.model : run.engine()->model(), ro.width, ro.height,
                           style);
    const double dt_frame = ro.speed / ro.fps;
    std::vector<unsigned char> rgb;
    std::ofstream raw;
    if (!raw_path.empty()) raw.open(raw_path, std::ios::binary);
    double render_s = 0, render_cpu = 0;
    for (int k = 0; k < n; ++k) {
      const double t = k * dt_frame;
      if (chain.model) {
        chain.advance(t);
      } else {
        step_to(t);
      }
      Overlay ov;
      const mjData* data = chain.data;
      if (chain.model) {
        ov = chain.overlay();
      } else {
        EngineSim& sim = *run.engine();
        const State s = sim.GetState();
        ov.t = run.time();
        ov.y = s.q[kY];
        if (!sc.open_loop) ov.y_d = sc.trajectory.Eval(ov.t)[0];
        ov.delta = sim.Delta();
        ov.psi = s.q[kPsi];
        data = sim.data();
      }
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = CpuSeconds();
      const bool profiled = profile_from >= 0 && k >= profile_from;
      if (profiled) CALLGRIND_TOGGLE_COLLECT;
      renderer.Render(data, ov, rgb);
      if (profiled) CALLGRIND_TOGGLE_COLLECT;
      render_cpu += CpuSeconds() - c0;
      render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (raw.is_open()) {
        raw.write(reinterpret_cast<const char*>(rgb.data()),
                  static_cast<std::streamsize>(rgb.size()));
        if (!raw) {
          std::fprintf(stderr, "render_frames: could not write %s\n", raw_path.c_str());
          return 1;
        }
      }
      if (!dump.empty() && at.count(k)) {
        const std::string path = dump + "/frame_" + std::to_string(k) + ".rgb";
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(rgb.data()),
                  static_cast<std::streamsize>(rgb.size()));
        if (!out) {
          std::fprintf(stderr, "render_frames: could not write %s\n", path.c_str());
          return 1;
        }
      }
    }
    std::printf(
        "%d frames at %dx%d: render %.3f s wall (%.2f ms/frame), %.3f s CPU (%.2f ms/frame)\n", n,
        ro.width, ro.height, render_s, 1e3 * render_s / std::max(n, 1), render_cpu,
        1e3 * render_cpu / std::max(n, 1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_frames: %s\n", e.what());
    return 1;
  }
  return 0;
}
