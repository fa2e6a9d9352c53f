// Tests of the headless renderer and the MP4 encoder (src/render/): frames render without a
// display, show what they should where the camera projects it, and encode to a video that ffprobe
// can read.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "io/input_error.h"
#include "io/output_error.h"
#include "io/scenario.h"
#include "model/params.h"
#include "mujoco/engine_sim.h"
#include "mujoco/mjcf_builder.h"
#include "render/frame_renderer.h"
#include "render/render_run.h"
#include "render/video_encoder.h"
#include "sim/scenario_run.h"
#include "support/test_params.h"
#include "support/video_probe.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

// the paper's initial state (Sec. 4), tilted by 0.01 rad (paper frame, z down: 35 km altitude)
State PaperStart() {
  State s;
  s.q << 0.0, 1000.0, -35000.0, 0.01, 0.01, 0.0;
  s.qd << 30.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  return s;
}

Overlay OverlayOf(EngineSim& sim) {
  const State s = sim.GetState();
  Overlay o;
  o.t = sim.time();
  o.y = s.q[kY];
  o.y_d = 1000.0;
  o.delta = sim.Delta();
  o.psi = s.q[kPsi];
  return o;
}

// a fresh folder under the test temp dir
std::string TempDir() {
  std::string pattern = (fs::path(testing::TempDir()) / "render_test_XXXXXX").string();
  char* dir = mkdtemp(pattern.data());
  EXPECT_NE(dir, nullptr);
  return dir ? dir : "";
}

struct Rgb {
  int r, g, b;
};

Rgb Pixel(const std::vector<unsigned char>& img, int width, int col, int row) {
  const size_t i = (static_cast<size_t>(row) * width + col) * 3;
  return {img[i], img[i + 1], img[i + 2]};
}

// the balloon marker's gold (1, 0.82, 0.2), shaded: red and green well above blue
bool IsGold(const Rgb& p) { return p.r > 150 && p.g > 110 && p.b < 0.6 * p.r; }
// the drawn rudder's red (0.9, 0.08, 0.08), shaded
bool IsRed(const Rgb& p) { return p.r > 100 && p.g < 0.45 * p.r && p.b < 0.45 * p.r; }

// is there a pixel with property `is` within `radius` pixels of (col, row)?
template <typename Pred>
bool FoundNear(const std::vector<unsigned char>& img, int w, int h, double col, double row,
               int radius, Pred is) {
  for (int r = static_cast<int>(row) - radius; r <= static_cast<int>(row) + radius; ++r) {
    for (int c = static_cast<int>(col) - radius; c <= static_cast<int>(col) + radius; ++c) {
      if (r >= 0 && r < h && c >= 0 && c < w && is(Pixel(img, w, c, r))) return true;
    }
  }
  return false;
}

class RenderTest : public testing::Test {
 protected:
  void SetUp() override {
    // headless: no X display may be needed
    unsetenv("DISPLAY");
    if (FindProgram("ffmpeg").empty() || FindProgram("ffprobe").empty()) have_ffmpeg_ = false;
  }
  bool have_ffmpeg_ = true;
};

TEST_F(RenderTest, FramesShowBalloonMarkerSkyAndGround) {
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  sim.SetDelta(0.01);
  constexpr int kW = 640, kH = 360;
  FrameRenderer r(sim.model(), kW, kH);
  std::vector<unsigned char> img;
  for (int frame = 0; frame < 3; ++frame) {
    for (int k = 0; k < 100; ++k) sim.Step();
    r.Render(sim.data(), OverlayOf(sim), img);
    ASSERT_EQ(img.size(), static_cast<size_t>(kW) * kH * 3);

    // not blank: many distinct colours
    std::set<int> colours;
    for (size_t i = 0; i < img.size(); i += 3 * 7) {
      colours.insert(img[i] << 16 | img[i + 1] << 8 | img[i + 2]);
    }
    EXPECT_GT(colours.size(), 50u) << "frame " << frame;

    // the balloon marker where the overview camera projects the balloon, and not far from it
    const int b = mj_name2id(sim.model(), mjOBJ_BODY, mjcf_names::kBalloon);
    const double* pb = sim.data()->xpos + 3 * b;
    double col = 0, row = 0;
    ASSERT_TRUE(r.Project(FrameRenderer::kOverview, pb, &col, &row));
    EXPECT_TRUE(FoundNear(img, kW, kH, col, row, 2, IsGold))
        << "no balloon marker near pixel (" << col << ", " << row << ") in frame " << frame;
    EXPECT_FALSE(FoundNear(img, kW, kH, col, row + 60, 2, IsGold));
    std::printf("frame %d: balloon marker at pixel (%.1f, %.1f)\n", frame, col, row);

    // sky (a point 40 km above the balloon) and ground (60 km ahead of the camera, on the ground)
    const double sky_W[3] = {pb[0], pb[1], pb[2] + 40e3};
    double sc = 0, sr = 0;
    bool sky_in_view = r.Project(FrameRenderer::kOverview, sky_W, &sc, &sr);
    if (!sky_in_view) {  // above the frame: the top row, at the balloon's column
      sc = col;
      sr = 0.25 * row;
    }
    const double az = 60.0 * M_PI / 180.0;  // FrameStyle's overview azimuth
    const double ground_W[3] = {pb[0] + 60e3 * std::cos(az), pb[1] + 60e3 * std::sin(az), 0.0};
    double gc = 0, gr = 0;
    ASSERT_TRUE(r.Project(FrameRenderer::kOverview, ground_W, &gc, &gr));
    const Rgb sky = Pixel(img, kW, static_cast<int>(sc) + 8, static_cast<int>(sr));
    const Rgb ground = Pixel(img, kW, static_cast<int>(gc) + 8, static_cast<int>(gr));
    std::printf("sky (%d, %d, %d) at (%.0f, %.0f), ground (%d, %d, %d) at (%.0f, %.0f)\n", sky.r,
                sky.g, sky.b, sc, sr, ground.r, ground.g, ground.b, gc, gr);
    EXPECT_GT(sky.b, sky.r + 20) << "the sky is blue";
    EXPECT_GE(ground.g + 10, ground.b) << "the ground is green-grey, not sky blue";
    EXPECT_GT(std::abs(sky.r - ground.r) + std::abs(sky.g - ground.g) + std::abs(sky.b - ground.b),
              40);
  }
}

TEST_F(RenderTest, TexturedStyleRenders) {
  // the model's skybox and checker ground instead of the untextured defaults
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  FrameStyle style;
  style.textures = true;
  constexpr int kW = 640, kH = 360;
  FrameRenderer r(sim.model(), kW, kH, style);
  std::vector<unsigned char> img;
  r.Render(sim.data(), OverlayOf(sim), img);
  const int b = mj_name2id(sim.model(), mjOBJ_BODY, mjcf_names::kBalloon);
  double col = 0, row = 0;
  ASSERT_TRUE(r.Project(FrameRenderer::kOverview, sim.data()->xpos + 3 * b, &col, &row));
  EXPECT_TRUE(FoundNear(img, kW, kH, col, row, 2, IsGold));
}

TEST_F(RenderTest, MultisampledStyleRendersWithTextAndLines) {
  // anti-aliased frames are read back through MuJoCo's resolve buffer (RGB), then painted
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  FrameStyle style;
  style.multisamples = 4;
  constexpr int kW = 640, kH = 360;
  FrameRenderer r(sim.model(), kW, kH, style);
  std::vector<unsigned char> img;
  r.Render(sim.data(), OverlayOf(sim), img);
  ASSERT_EQ(img.size(), static_cast<size_t>(kW) * kH * 3);
  const int b = mj_name2id(sim.model(), mjOBJ_BODY, mjcf_names::kBalloon);
  double col = 0, row = 0;
  ASSERT_TRUE(r.Project(FrameRenderer::kOverview, sim.data()->xpos + 3 * b, &col, &row));
  EXPECT_TRUE(FoundNear(img, kW, kH, col, row, 2, IsGold));
  // the text overlay at the top left: its grey labels (0.7 = 179) and white values
  int text = 0;
  for (int rr = 4; rr < 40; ++rr) {
    for (int cc = 4; cc < 200; ++cc) text += Pixel(img, kW, cc, rr).r > 160;
  }
  EXPECT_GT(text, 20) << "no overlay text at the top left";
}

TEST_F(RenderTest, SubmitAndFinishComeInPairs) {
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  FrameRenderer r(sim.model(), 320, 240);
  std::vector<unsigned char> rgba;
  EXPECT_THROW(r.Finish(rgba), std::logic_error);
  r.Submit(sim.data(), OverlayOf(sim));
  EXPECT_THROW(r.Submit(sim.data(), OverlayOf(sim)), std::logic_error);
  r.Finish(rgba);
  EXPECT_EQ(rgba.size(), 320u * 240u * 4u);
  // RGBA rows from the bottom: the same picture as Render()'s RGB rows from the top
  std::vector<unsigned char> rgb, again;
  ToRgbTopDown(rgba, 320, 240, rgb);
  r.Render(sim.data(), OverlayOf(sim), again);
  EXPECT_EQ(rgb, again);
  EXPECT_THROW(ToRgbTopDown(rgb, 320, 240, again), std::invalid_argument);
}

TEST_F(RenderTest, RudderVisiblyDeflects) {
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  constexpr int kW = 640, kH = 360;
  FrameRenderer r(sim.model(), kW, kH);
  // centroid of the drawn rudder's red pixels in the sail inset, for delta = -0.1 and +0.1 rad
  double centroid[2][2] = {};
  const double deltas[2] = {-0.1, 0.1};
  for (int k = 0; k < 2; ++k) {
    Overlay o = OverlayOf(sim);
    o.delta = deltas[k];
    std::vector<unsigned char> img;
    r.Render(sim.data(), o, img);
    const int g = mj_name2id(sim.model(), mjOBJ_GEOM, "rudder");
    double col = 0, row = 0;
    ASSERT_TRUE(r.Project(FrameRenderer::kSail, sim.data()->geom_xpos + 3 * g, &col, &row));
    double n = 0, sc = 0, sr = 0;
    for (int rr = static_cast<int>(row) - 40; rr <= static_cast<int>(row) + 40; ++rr) {
      for (int cc = static_cast<int>(col) - 40; cc <= static_cast<int>(col) + 40; ++cc) {
        if (rr < 0 || rr >= kH || cc < 0 || cc >= kW || !IsRed(Pixel(img, kW, cc, rr))) continue;
        n += 1;
        sc += cc;
        sr += rr;
      }
    }
    ASSERT_GT(n, 20) << "no drawn rudder near its hinge for delta = " << deltas[k];
    centroid[k][0] = sc / n;
    centroid[k][1] = sr / n;
  }
  // 2 x 0.5 rad drawn (gain 5) moves the rudder's centre by about 0.5 m, dozens of pixels
  const double moved = std::hypot(centroid[1][0] - centroid[0][0], centroid[1][1] - centroid[0][1]);
  std::printf("rudder centroid moved %.1f pixels between delta = -0.1 and +0.1 rad\n", moved);
  EXPECT_GT(moved, 5.0);
}

TEST_F(RenderTest, EncodesShortMp4) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const std::string dir = TempDir();
  const std::string out = dir + "/short.mp4";
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  sim.SetDelta(0.01);
  constexpr int kW = 320, kH = 240, kFrames = 10;
  FrameRenderer r(sim.model(), kW, kH);
  VideoEncoder enc(out, kW, kH, 30);
  std::vector<unsigned char> img;
  for (int i = 0; i < kFrames; ++i) {
    for (int k = 0; k < 50; ++k) sim.Step();
    r.Render(sim.data(), OverlayOf(sim), img);
    enc.WriteFrame(img.data());
  }
  EXPECT_FALSE(fs::exists(out)) << "the video appears only when complete";
  enc.Close();
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(enc.temp_path()));
  int frames = 0, w = 0, h = 0;
  ASSERT_TRUE(ProbeVideo(out, &frames, &w, &h));
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(w, kW);
  EXPECT_EQ(h, kH);
}

// SIGKILL to the ffmpeg processes whose last argument is path (found in /proc); their number
int KillFfmpegWriting(const std::string& path) {
  int killed = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    std::vector<std::string> argv;
    for (std::string a; std::getline(in, a, '\0');) argv.push_back(a);
    if (argv.size() < 2 || argv.back() != path) continue;
    if (fs::path(argv[0]).filename() != "ffmpeg") continue;
    if (kill(std::stoi(pid), SIGKILL) == 0) ++killed;
  }
  return killed;
}

TEST_F(RenderTest, MissingFolderIsRefusedBeforeFfmpegStarts) {
  const std::string dir = TempDir();
  const std::string out = dir + "/no/such/folder/video.mp4";
  try {
    VideoEncoder enc(out, 64, 64, 30);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(RenderTest, FailedEncodeLeavesNoFile) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  // ffmpeg killed while encoding: the frames stop being accepted, nothing is left behind
  const std::string dir = TempDir();
  const std::string out = dir + "/video.mp4";
  std::vector<unsigned char> img(64 * 64 * 3, 128);
  EXPECT_THROW(
      {
        VideoEncoder enc(out, 64, 64, 30);
        enc.WriteFrame(img.data());
        // this encoder's ffmpeg only (its command line names the unique temporary file)
        // (polled: the shell of popen may not have started it yet; 60 s at most)
        int killed = 0;
        for (int i = 0; i < 6000 && killed == 0; ++i) {
          killed = KillFfmpegWriting(enc.temp_path());
          if (killed == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        ASSERT_EQ(killed, 1);
        for (int i = 0; i < 2000; ++i) enc.WriteFrame(img.data());
        enc.Close();
      },
      OutputError);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(RenderTest, TwoEncodersOfOneFileUseTheirOwnTemporaryFiles) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const std::string out = TempDir() + "/same.mp4";
  VideoEncoder a(out, 64, 64, 30), b(out, 64, 64, 30);
  EXPECT_NE(a.temp_path(), b.temp_path());
  std::vector<unsigned char> img(64 * 64 * 3, 200);
  for (int i = 0; i < 5; ++i) a.WriteFrame(img.data());
  for (int i = 0; i < 7; ++i) b.WriteFrame(img.data());
  a.Close();
  b.Close();
  int frames = 0, w = 0, h = 0;
  ASSERT_TRUE(ProbeVideo(out, &frames, &w, &h));
  EXPECT_EQ(frames, 7);  // the last one closed
}

TEST_F(RenderTest, FindProgramSkipsFoldersAndFilesThatCannotRun) {
  const std::string dir = TempDir();
  fs::create_directory(dir + "/ffmpeg");  // a folder has the x bit but is no program
  std::ofstream(dir + "/notexec") << "#!/bin/sh\n";
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", dir.c_str(), 1);
  EXPECT_EQ(FindProgram("ffmpeg"), "");
  EXPECT_EQ(FindProgram("notexec"), "");
  std::ofstream(dir + "/prog") << "#!/bin/sh\n";
  fs::permissions(dir + "/prog", fs::perms::owner_all);
  EXPECT_EQ(FindProgram("prog"), dir + "/prog");
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(FindProgram(dir + "/ffmpeg"), "");
}

// a whole MP4 passes; one cut short (as a file-size limit hit while ffmpeg writes its trailer
// leaves it, with ffmpeg still exiting 0), an empty file and other bytes do not
TEST_F(RenderTest, Mp4ProblemFindsIncompleteVideos) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const std::string dir = TempDir();
  const std::string out = dir + "/whole.mp4";
  {
    VideoEncoder enc(out, 64, 64, 30);
    std::vector<unsigned char> img(64 * 64 * 3, 90);
    for (int i = 0; i < 20; ++i) enc.WriteFrame(img.data());
    enc.Close();
  }
  const auto problem_of = [&](const std::string& bytes) {
    const std::string p = dir + "/probe.mp4";
    std::ofstream(p, std::ios::binary) << bytes;
    const int fd = open(p.c_str(), O_RDONLY);
    const std::string why = Mp4Problem(fd);
    close(fd);
    return why;
  };
  std::ifstream in(out, std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(whole.size(), 100u);
  EXPECT_EQ(problem_of(whole), "");
  EXPECT_NE(problem_of(whole.substr(0, whole.size() / 2)), "");
  EXPECT_NE(problem_of(whole.substr(0, whole.size() - 1)).find("cut short"), std::string::npos);
  EXPECT_EQ(problem_of(""), "is empty");
  EXPECT_NE(problem_of("t_s,x_m\n0,1\n"), "");
  // the boxes alone, without the frames (what ffmpeg leaves when the header was the last write)
  EXPECT_NE(problem_of(whole.substr(0, 32)), "");
}

TEST_F(RenderTest, EncoderRejectsOddSize) {
  EXPECT_THROW(VideoEncoder("x.mp4", 321, 240, 30), std::runtime_error);
  EXPECT_THROW(VideoEncoder("x.mp4", 320, 240, 0), std::runtime_error);
}

TEST_F(RenderTest, RenderRunSamplesSimulatedTime) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const Params p = PaperParams();
  EngineSim sim(p, 0.1);
  sim.SetState(PaperStart());
  sim.SetDelta(0.01);
  RenderOptions o;
  o.out = TempDir() + "/run.mp4";
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  o.speed = 50;  // 5 s of simulated time per frame
  o.progress = false;
  std::vector<double> times;
  o.on_frame = [&](int k, double t, const std::vector<unsigned char>& rgb) {
    EXPECT_EQ(k, static_cast<int>(times.size()));
    EXPECT_EQ(rgb.size(), 320u * 240u * 3u);
    times.push_back(t);
  };
  auto advance = [](EngineSim& e, double t) {
    while (e.time() < t - 0.05) e.Step();
  };
  const RenderStats st = RenderRun(sim, advance, OverlayOf, 100.0, o);
  // 100 s at 5 s per frame: frames at t = 0, 5, ..., 95
  EXPECT_EQ(st.frames, 20);
  ASSERT_EQ(times.size(), 20u);
  for (size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 5.0 * k, 1e-9);
  int frames = 0, w = 0, h = 0;
  ASSERT_TRUE(ProbeVideo(o.out, &frames, &w, &h));
  EXPECT_EQ(frames, 20);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
}

// The paper scenario's video frames 150 and 576 (t = 1250 s and 4800 s) against the same frames of
// the renderer before issue 13 (tests/golden/video_frame_*_before_issue13.png, made by
// benchmarks/render_frames at commit 4037a0b on Mesa 22.3's llvmpipe). The text overlays, labels,
// inset frames, sky and readback give the same pixels; the lines differ a little: all lines of a
// colour are now one draw with world coordinates instead of one draw per line with its own
// transform, so float rounding moves some line pixels and some depth ties (the grid on the ground
// 100 km away, the dashed plumb line along the tether) by a pixel. Measured: 0.12% and 0.08% of
// the pixels differ. Another rasterizer draws other pixels, so the test runs only on the one the
// references were made with.
TEST_F(RenderTest, FramesEqualThoseOfTheRendererBeforeIssue13) {
  if (!have_ffmpeg_) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const Scenario sc =
      LoadScenario(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/paper_orbit_change.toml");
  RenderOptions ro;  // the defaults of `stratosat render`: 1280x720, 30 fps, the run in 40 s
  ro.speed = sc.duration / 40.0;
  ScenarioRun run(sc, "mujoco");
  EngineSim& sim = *run.engine();
  FrameStyle style;
  style.title = sc.name;
  style.wind_balloon = sim.params().V35;
  style.wind_sail = sim.params().V20;
  FrameRenderer r(sim.model(), 1280, 720, style);
  {
    OffscreenContext gl;
    const auto get_string = gl.Function<const unsigned char* (*)(unsigned)>("glGetString");
    const std::string version = reinterpret_cast<const char*>(get_string(0x1F02));  // GL_VERSION
    if (version.find("Mesa 22.3") == std::string::npos) {
      GTEST_SKIP() << "the references were drawn by Mesa 22.3, this is " << version;
    }
  }
  const double dt_frame = ro.speed / ro.fps;
  std::vector<unsigned char> img;
  for (int k = 0; k <= 576; ++k) {
    while (!run.done() && run.time() < k * dt_frame - 0.5 * sc.dt) run.Step();
    const State s = sim.GetState();
    Overlay ov;
    ov.t = run.time();
    ov.y = s.q[kY];
    ov.y_d = sc.trajectory.Eval(ov.t)[0];
    ov.delta = sim.Delta();
    ov.psi = s.q[kPsi];
    if (k != 150 && k != 576) {
      r.SkipFrame(sim.data(), ov);  // the ground track grows as in the video
      continue;
    }
    r.Render(sim.data(), ov, img);
    const std::string ref_path = std::string(STRATOSAT_SOURCE_DIR) + "/tests/golden/video_frame_" +
                                 std::to_string(k) + "_before_issue13.png";
    // the reference decoded to raw RGB by ffmpeg (binary: read with fread)
    std::string ref;
    FILE* p = popen(
        ("ffmpeg -loglevel error -i '" + ref_path + "' -f rawvideo -pix_fmt rgb24 -").c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[65536];
    for (size_t got; (got = std::fread(buf, 1, sizeof buf, p)) > 0;) ref.append(buf, got);
    ASSERT_EQ(pclose(p), 0);
    ASSERT_EQ(ref.size(), img.size());
    int differ = 0, max_diff = 0;
    for (size_t i = 0; i < img.size(); i += 3) {
      int d = 0;
      for (int c = 0; c < 3; ++c) {
        d = std::max(d, std::abs(img[i + c] - static_cast<unsigned char>(ref[i + c])));
      }
      differ += d > 0;
      max_diff = std::max(max_diff, d);
    }
    const double share = differ / (1280.0 * 720.0);
    std::printf(
        "frame %d: %d pixels (%.3f%%) differ from the renderer before issue 13, by up to %d\n", k,
        differ, 100 * share, max_diff);
    // 0.3%: about twice the share measured on the line pixels (0.12%, 0.08%); a shifted overlay,
    // label or inset, or a changed sky, changes far more pixels
    EXPECT_LT(share, 0.003) << "frame " << k;
  }
}

TEST(RenderRunTest, FrameCount) {
  RenderOptions o;
  o.fps = 30;
  o.speed = 250;
  EXPECT_EQ(VideoFrameCount(10000, o), 1200);  // the paper's run in 40 s
  EXPECT_EQ(VideoFrameCount(0, o), 1);         // at least the first frame
  o.speed = 1e9;
  EXPECT_EQ(VideoFrameCount(10000, o), 1);
  // 1e7 s at 1 s per video s: 3e8 frames, refused without the flag, accepted with it
  o.speed = 1;
  EXPECT_THROW(VideoFrameCount(1e7, o), InputError);
  o.allow_large_output = true;
  EXPECT_EQ(VideoFrameCount(1e7, o), 300000000);
  // never more than an int holds
  o.speed = 1e-300;
  EXPECT_THROW(VideoFrameCount(1e7, o), InputError);
  o.speed = 250;
  o.allow_large_output = false;
  // 100000 frames exactly is accepted, one more is not
  EXPECT_EQ(VideoFrameCount(100000 * 250.0 / 30, o), 100000);
  EXPECT_THROW(VideoFrameCount(100001 * 250.0 / 30, o), InputError);
  for (double fps : {0.0, -1.0, 0.5, 240.5, double(NAN), double(INFINITY)}) {
    o.fps = fps;
    EXPECT_THROW(VideoFrameCount(100, o), InputError) << fps;
  }
  o.fps = 30;
  for (double speed : {0.0, -1.0, 1.1e9, double(NAN), double(INFINITY)}) {
    o.speed = speed;
    EXPECT_THROW(VideoFrameCount(100, o), InputError) << speed;
  }
}

TEST(RenderRunTest, ParseSize) {
  int w = 0, h = 0;
  ParseSize("1280x720", &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  for (const char* bad : {"1280", "1280x", "x720", "1281x720", "1280x720x3", "8x8", "1280*720",
                          "99999999999x720", "1280x99999999999", "+1280x720", " 1280x720",
                          "1280x720 ", "-16x16", "0x0", "8194x720", "1280.0x720", ""}) {
    EXPECT_THROW(ParseSize(bad, &w, &h), std::runtime_error) << bad;
  }
}

}  // namespace
}  // namespace stratosat
