#include "render/render_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/input_error.h"
#include "render/video_encoder.h"

namespace stratosat {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// one line, redrawn in place: [#####.....]  45%  540/1200 frames  t = 4500 s  28 fps  ETA 24 s
void DrawProgress(int done, int total, double t_sim, double wall) {
  constexpr int kBar = 30;
  const double f = total > 0 ? static_cast<double>(done) / total : 1.0;
  char bar[kBar + 1];
  for (int i = 0; i < kBar; ++i) bar[i] = i < static_cast<int>(f * kBar) ? '#' : '.';
  bar[kBar] = '\0';
  const double fps = wall > 0 ? done / wall : 0.0;
  const double eta = fps > 0 ? (total - done) / fps : 0.0;
  std::fprintf(stderr, "\r[%s] %3.0f%%  %d/%d frames  t = %.0f s  %.1f fps  ETA %.0f s ", bar,
               100 * f, done, total, t_sim, fps, eta);
  std::fflush(stderr);
}

}  // namespace

void ParseSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 || h % 2) {
    throw InputError("command line", "--size", "\"" + text + "\" is not a frame size",
                     "WIDTHxHEIGHT, even numbers from 16 to 8192, e.g. 1280x720");
  }
  *width = w;
  *height = h;
}

RenderStats RenderRun(EngineSim& sim, const std::function<void(EngineSim&, double)>& advance,
                      const std::function<Overlay(EngineSim&)>& overlay, double duration,
                      const RenderOptions& opts) {
  if (!(opts.fps > 0) || !std::isfinite(opts.fps)) {
    throw InputError("command line", "--fps", "out of range", "a positive frame rate [1/s]");
  }
  if (!(opts.speed > 0) || !std::isfinite(opts.speed)) {
    throw InputError("command line", "--speed", "out of range",
                     "a positive number of simulated seconds per video second");
  }
  if (!(duration >= 0) || !std::isfinite(duration)) {
    throw InputError("command line", "duration", "out of range", "a finite time >= 0 s");
  }
  const auto t0 = Clock::now();
  RenderStats stats;
  const std::filesystem::path out(opts.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());

  // frame k at t_k = t_start + k * dt_frame; the last frame at or before the end
  const double dt_frame = opts.speed / opts.fps;
  const int n = std::max(1, static_cast<int>(std::ceil(duration / dt_frame - 1e-9)));
  const double t_start = sim.time();
  FrameStyle style = opts.style;
  if (std::isnan(style.wind_balloon)) style.wind_balloon = sim.params().V35;
  if (std::isnan(style.wind_sail)) style.wind_sail = sim.params().V20;
  FrameRenderer renderer(sim.model(), opts.width, opts.height, style);
  VideoEncoder encoder(opts.out, opts.width, opts.height, opts.fps);
  const bool bar = opts.progress && isatty(STDERR_FILENO);
  std::vector<unsigned char> rgb;
  for (int k = 0; k < n; ++k) {
    auto ts = Clock::now();
    advance(sim, t_start + k * dt_frame);
    stats.simulate_s += Since(ts);
    ts = Clock::now();
    renderer.Render(sim.data(), overlay(sim), rgb);
    stats.render_s += Since(ts);
    if (opts.on_frame) opts.on_frame(k, sim.time(), rgb);
    ts = Clock::now();
    encoder.WriteFrame(rgb.data());
    stats.encode_s += Since(ts);
    ++stats.frames;
    if (bar && (k % 5 == 0 || k == n - 1)) DrawProgress(k + 1, n, sim.time(), Since(t0));
  }
  const auto tc = Clock::now();
  encoder.Close();
  stats.encode_s += Since(tc);
  stats.wall_s = Since(t0);
  if (bar) std::fprintf(stderr, "\n");
  return stats;
}

}  // namespace stratosat
