// stratosat_render_demo: renders an open-loop run to an MP4, end to end (until the CLI's
// `stratosat render SCENARIO` exists).
//
//   stratosat_render_demo [--params FILE] [--out FILE.mp4] [--size 1280x720] [--fps 30]
//                         [--speed 250] [--duration 10000] [--delta 0.01] [--dt 0.1]
//                         [--still FILE.png --still-time T --still-size 640x360]
//
// The run: the paper's initial state (Sec. 4) tilted by 0.01 rad, q = [0, 1000, -35000, 0.01, 0.01,
// 0], qd = [30, 0, 0, 0, 0, 0] (paper frame, z down: 35 km altitude), constant rudder delta. The
// overlay's y_d is the paper's reference trajectory, eq. (21), y_d(t) = -500 tanh(1e-3 t - 5) +
// 500, shown for orientation only: the open-loop rudder does not follow it.
//
// Exit codes: 0 success, 1 internal error, 2 bad input.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "engine_sim.h"
#include "input_error.h"
#include "params.h"
#include "render/render_run.h"
#include "render/video_encoder.h"

int main(int argc, char** argv) {
  using namespace stratosat;
  CLI::App app{"stratosat_render_demo: an open-loop run rendered to MP4"};
  std::string params = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";
  RenderOptions o;
  o.style.rudder_gain = 10.0;  // the open-loop 0.57 deg needs more exaggeration than the default
  std::string size = "1280x720", still, still_size = "640x360";
  double duration = 10000.0, delta = 0.01, dt = 0.1, still_time = 5000.0;
  app.add_option("--params", params, "parameter file (TOML)");
  app.add_option("--out", o.out, "output video (.mp4)");
  app.add_option("--size", size, "frame size WIDTHxHEIGHT");
  app.add_option("--fps", o.fps, "video frame rate [1/s]");
  app.add_option("--speed", o.speed, "simulated seconds per video second");
  app.add_option("--duration", duration, "simulated time [s]");
  app.add_option("--delta", delta, "constant rudder deflection [rad]");
  app.add_option("--dt", dt, "simulation time step [s]");
  app.add_option("--rudder-gain", o.style.rudder_gain, "drawn rudder angle / true delta");
  app.add_option("--still", still, "also save the frame nearest --still-time as an image");
  app.add_option("--still-time", still_time, "simulated time of the still [s]");
  app.add_option("--still-size", still_size, "size of the still WIDTHxHEIGHT");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    ParseSize(size, &o.width, &o.height);
    int sw = 0, sh = 0;
    if (!still.empty()) ParseSize(still_size, &sw, &sh);
    const Params p = LoadParams(params);
    if (!(dt > 0) || !(dt <= 1.0))
      throw InputError("command line", "--dt", "out of range", "0 < dt <= 1 s");
    if (!(std::fabs(delta) <= p.delta_max)) {
      throw InputError("command line", "--delta", "out of range",
                       "|delta| <= rudder.delta_max = " + std::to_string(p.delta_max) + " rad");
    }
    if (o.style.title.empty()) {
      char title[128];
      std::snprintf(title, sizeof title, "open loop, delta = %g rad (render demo)", delta);
      o.style.title = title;
    }
    EngineSim sim(p, dt);
    State s;
    s.q << 0.0, 1000.0, -35000.0, 0.01, 0.01, 0.0;
    s.qd << 30.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    sim.SetState(s);
    sim.SetDelta(delta);

    auto advance = [dt](EngineSim& e, double t) {
      while (e.time() < t - 0.5 * dt) e.Step();
    };
    auto overlay = [](EngineSim& e) {
      const State st = e.GetState();
      Overlay ov;
      ov.t = e.time();
      ov.y = st.q[kY];
      ov.y_d = -500.0 * std::tanh(1e-3 * ov.t - 5.0) + 500.0;  // eq. (21)
      ov.delta = e.Delta();
      ov.psi = st.q[kPsi];
      return ov;
    };
    const double dt_frame = o.speed / o.fps;
    const int still_k = static_cast<int>(std::lround(still_time / dt_frame));
    if (!still.empty()) {
      o.on_frame = [&](int k, double, const std::vector<unsigned char>& rgb) {
        if (k == still_k) WriteImage(still, rgb.data(), o.width, o.height, sw, sh);
      };
    }
    const RenderStats st = RenderRun(sim, advance, overlay, duration, o);
    std::fprintf(stderr,
                 "wrote %s: %d frames %dx%d, %.1f s of video, wall %.1f s (simulate %.1f s, render "
                 "%.1f s, encode %.1f s), %.1f frames/s\n",
                 o.out.c_str(), st.frames, o.width, o.height, st.frames / o.fps, st.wall_s,
                 st.simulate_s, st.render_s, st.encode_s, st.frames / st.wall_s);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
