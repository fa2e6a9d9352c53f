#include "render/render_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "io/input_error.h"
#include "render/frame_queue.h"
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

namespace {

std::string Figure(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

void ParseSize(const std::string& text, int* width, int* height) {
  const auto bad = [&] {
    throw InputError("command line", "--size", "\"" + text + "\" is not a frame size",
                     "WIDTHxHEIGHT, even numbers from 16 to 8192, e.g. 1280x720");
  };
  // digits, 'x', digits and nothing else; at most 4 digits each, so the conversion cannot overflow
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) bad();
  const std::string a = text.substr(0, x), b = text.substr(x + 1);
  for (const std::string& d : {a, b}) {
    if (d.empty() || d.size() > 4 || d.find_first_not_of("0123456789") != std::string::npos) bad();
  }
  const int w = std::stoi(a), h = std::stoi(b);
  if (w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 || h % 2) bad();
  *width = w;
  *height = h;
}

int VideoFrameCount(double duration, const RenderOptions& opts) {
  if (!(opts.fps >= kMinFps && opts.fps <= kMaxFps)) {
    throw InputError("command line", "--fps", "out of range: " + Figure(opts.fps),
                     "1 <= fps <= 240 frames per second");
  }
  if (!(opts.speed > 0 && opts.speed <= kMaxSpeed)) {
    throw InputError("command line", "--speed", "out of range: " + Figure(opts.speed),
                     "0 < speed <= 1e9 simulated seconds per video second");
  }
  if (!(duration >= 0) || !std::isfinite(duration)) {
    throw InputError("scenario", "simulation.duration", "out of range: " + Figure(duration),
                     "a finite time >= 0 s");
  }
  // in double: a tiny speed gives a huge (or infinite) count, refused below instead of overflowing
  const double dt_frame = opts.speed / opts.fps;
  const double n = std::max(1.0, std::ceil(duration / dt_frame - 1e-9));
  const std::string figure = "the video would have " + Figure(n) + " frames (" +
                             Figure(n / opts.fps / 60) + " min at " + Figure(opts.fps) + " fps)";
  if (!(n <= static_cast<double>(INT_MAX))) {
    throw InputError("command line", "--speed", figure + ", more than can be rendered",
                     "at most 2147483647 frames: a larger --speed or a smaller --fps");
  }
  if (n > kMaxVideoFrames && !opts.allow_large_output) {
    throw InputError("command line", "--speed", figure + ", above the limit of 100000 frames",
                     "a larger --speed or a smaller --fps, or --allow-large-output");
  }
  return static_cast<int>(n);
}

RenderStats RenderRun(EngineSim& sim, const std::function<void(EngineSim&, double)>& advance,
                      const std::function<Overlay(EngineSim&)>& overlay, double duration,
                      const RenderOptions& opts) {
  RenderSource source;
  source.model = sim.model();
  source.data = sim.data();
  source.time = [&sim] { return sim.time(); };
  source.advance = [&sim, &advance](double t) { advance(sim, t); };
  source.overlay = [&sim, &overlay] { return overlay(sim); };
  RenderOptions o = opts;
  if (std::isnan(o.style.wind_balloon)) o.style.wind_balloon = sim.params().V35;
  if (std::isnan(o.style.wind_sail)) o.style.wind_sail = sim.params().V20;
  return RenderRun(source, duration, o);
}

RenderStats RenderRun(const RenderSource& source, double duration, const RenderOptions& opts) {
  if (!source.model || !source.data || !source.time || !source.advance || !source.overlay) {
    throw std::invalid_argument("RenderRun: the source lacks its model, data or functions");
  }
  const int n = VideoFrameCount(duration, opts);
  const double dt_frame = opts.speed / opts.fps;
  const auto t0 = Clock::now();
  RenderStats stats;
  // the output and ffmpeg checked (and the temporary file created) before the first frame
  VideoEncoder encoder(opts.out, opts.width, opts.height, opts.fps, FrameLayout::kRgbaBottomUp);

  // frame k at t_k = t_start + k * dt_frame; the last frame at or before the end
  const double t_start = source.time();
  FrameRenderer renderer(source.model, opts.width, opts.height, opts.style);
  const bool bar = opts.progress && isatty(STDERR_FILENO);

  // the writer thread: frames from the queue into ffmpeg's pipe; a failure stops the queue, and
  // is rethrown here
  FrameQueue queue(kVideoQueueDepth, encoder.frame_bytes());
  std::exception_ptr write_error;
  double write_s = 0;
  std::thread writer([&] {
    try {
      while (FrameQueue::Frame* f = queue.Pop()) {
        const auto tw = Clock::now();
        encoder.WriteFrame(f->data());
        write_s += Since(tw);
        queue.Release(f);
      }
    } catch (...) {
      write_error = std::current_exception();
      queue.Abort();
    }
  });
  // on every way out (advance() throws, an interrupt): the writer stopped before the encoder goes
  struct JoinWriter {
    FrameQueue& q;
    std::thread& t;
    ~JoinWriter() {
      if (t.joinable()) {
        q.Abort();
        t.join();
      }
    }
  } join_writer{queue, writer};

  std::vector<unsigned char> rgb;  // for on_frame: RGB rows from the top
  auto ts = Clock::now();
  source.advance(t_start);
  stats.simulate_s += Since(ts);
  double t_frame = source.time();
  ts = Clock::now();
  renderer.Submit(source.data, source.overlay());
  stats.render_s += Since(ts);
  for (int k = 0; k < n; ++k) {
    // frame k is with the rasterizer's threads: meanwhile the simulation goes on to frame k + 1
    // (Submit copied the state it draws)
    Overlay next;
    double t_next = 0;
    if (k + 1 < n) {
      ts = Clock::now();
      source.advance(t_start + (k + 1) * dt_frame);
      next = source.overlay();
      t_next = source.time();
      stats.simulate_s += Since(ts);
    }
    ts = Clock::now();
    FrameQueue::Frame* f = queue.Acquire();  // waits while the encoder is behind
    stats.encode_s += Since(ts);
    if (!f) break;  // the writer failed: rethrown below
    ts = Clock::now();
    renderer.Finish(*f);
    stats.render_s += Since(ts);
    if (opts.on_frame) {
      ToRgbTopDown(*f, opts.width, opts.height, rgb);
      opts.on_frame(k, t_frame, rgb);
    }
    queue.Push(f);
    ++stats.frames;
    if (k + 1 < n) {
      ts = Clock::now();
      renderer.Submit(source.data, next);
      stats.render_s += Since(ts);
      t_frame = t_next;
    }
    if (bar && (k % 5 == 0 || k == n - 1)) DrawProgress(k + 1, n, t_frame, Since(t0));
  }
  const auto tc = Clock::now();
  queue.Close();
  writer.join();
  if (write_error) std::rethrow_exception(write_error);
  encoder.Close();
  stats.encode_s += Since(tc);
  stats.write_s = write_s;
  stats.max_queued = queue.max_queued();
  stats.wall_s = Since(t0);
  if (bar) std::fprintf(stderr, "\n");
  return stats;
}

}  // namespace stratosat
