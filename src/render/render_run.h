// A simulation rendered to an MP4: the video samples simulated time, the simulation steps at its
// own step in between.
//
// Frame k shows the state at t_k = k * speed / fps [s] (speed: simulated seconds per video second),
// for k = 0 .. n - 1 with n = max(1, ceil(duration * fps / speed)): 10000 s at the defaults (30
// fps, speed 250) is 1200 frames, 40 s of video. n is computed in double and checked before it
// becomes an int: at most kMaxVideoFrames unless allow_large_output, never above 2^31 - 1.
#ifndef STRATOSAT_RENDER_RENDER_RUN_H_
#define STRATOSAT_RENDER_RENDER_RUN_H_

#include <climits>
#include <functional>
#include <string>
#include <vector>

#include "mujoco/engine_sim.h"
#include "render/frame_renderer.h"

namespace stratosat {

inline constexpr double kMinFps = 1, kMaxFps = 240;  // [1/s]: what video players show
// [simulated s per video s]: 1e9 puts the longest scenario (1e7 s) into one frame
inline constexpr double kMaxSpeed = 1e9;
// frames without allow_large_output: 100000 is 55 min of video at 30 fps
inline constexpr double kMaxVideoFrames = 100000;

struct RenderOptions {
  std::string out = "out/video.mp4";
  int width = 1280, height = 720;   // [pixels], even
  double fps = 30;                  // video frame rate [1/s]
  double speed = 250;               // simulated seconds per video second: 10000 s -> 40 s
  bool progress = true;             // progress bar on stderr (only when stderr is a terminal)
  bool allow_large_output = false;  // more than kMaxVideoFrames frames
  FrameStyle style;                 // what the frames look like
  // optional: called with each frame (index k, simulated time [s], RGB rows from the top)
  std::function<void(int, double, const std::vector<unsigned char>&)> on_frame;
};

// Where the time of a render went. The three stages overlap: the simulation of frame k + 1 runs
// while the rasterizer's threads draw frame k, and a writer thread hands the frames to ffmpeg
// through a queue of kVideoQueueDepth frames while the next ones render. The stage times are
// the rendering thread's.
struct RenderStats {
  int frames = 0;         // frames written
  double wall_s = 0;      // total wall time [s]
  double render_s = 0;    // drawing and reading back frames [s]
  double encode_s = 0;    // waiting for the encoder: queue full, and its finish [s]
  double simulate_s = 0;  // advance() [s]
  double write_s = 0;     // the writer thread's time in pipe writes (blocked while ffmpeg is busy)
  int max_queued = 0;     // most frames that waited in the queue at once
};

// frames between the renderer and the writer thread: 4 frames of 1280x720 RGBA are 15 MB
inline constexpr int kVideoQueueDepth = 4;

// What RenderRun draws of a simulation, whatever its engine: the rigid EngineSim (its own model
// and data), or the segmented tether's ChainSim (its data drawn in its display model,
// chain_display.h, with the nodes in the overlay).
struct RenderSource {
  const mjModel* model = nullptr;  // the model drawn (FrameRenderer's required names)
  // the simulation's state in that model's layout; qpos, qvel, ctrl and time are read at every frame
  const mjData* data = nullptr;
  std::function<double()> time;  // simulated time now [s]
  std::function<void(double)>
      advance;                       // steps (at the simulation's own step) until time() >= t [s]
  std::function<Overlay()> overlay;  // the numbers shown, and a segmented tether's nodes, now
};

// Renders the source from its current state to duration [s] of simulated time into opts.out.
// The style's winds are drawn as given (NaN: no arrows).
// Everything is checked before the first frame: the options (VideoFrameCount), the output (a regular
// file or a new name in an existing, writable folder; io/atomic_file.h) and ffmpeg (VideoEncoder).
// Throws InputError for those, OutputError when ffmpeg fails or the video cannot be written, and
// whatever advance() throws; the output is then unchanged and no temporary file is left;
// std::invalid_argument for a source without its model, data or functions.
RenderStats RenderRun(const RenderSource& source, double duration, const RenderOptions& opts);

// The same for the rigid engine sim:
//   advance(sim, t):  steps the simulation (at its own step) until sim.time() reaches t [s]
//   overlay(sim):     the numbers shown for the current state (Overlay: t, y, y_d, delta, psi)
// with the style's winds, when NaN, sim.params()' V35 and V20.
RenderStats RenderRun(EngineSim& sim, const std::function<void(EngineSim&, double)>& advance,
                      const std::function<Overlay(EngineSim&)>& overlay, double duration,
                      const RenderOptions& opts);

// the number of frames n (above) for a run of duration [s]; throws InputError for fps or speed out
// of range and for too many frames, with the figure
int VideoFrameCount(double duration, const RenderOptions& opts);

// "WxH" (digits only) -> width, height; throws InputError naming the accepted form
void ParseSize(const std::string& text, int* width, int* height);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_RENDER_RUN_H_
