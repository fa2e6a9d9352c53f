// Frames and videos of a segmented tether (render/frame_renderer.h with a chain's nodes,
// render/chain_display.h, RenderRun): the tether drawn through its exaggerated nodes where the
// camera projects them, the shape panel at true scale, and an MP4 of a short closed-loop run.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/scenario.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/chain_sim.h"
#include "mujoco/engine_sim.h"
#include "mujoco/mjcf_builder.h"
#include "render/bow_panel.h"
#include "render/chain_display.h"
#include "render/frame_renderer.h"
#include "render/render_run.h"
#include "render/tether_bow.h"
#include "render/video_encoder.h"
#include "sim/scenario_run.h"
#include "support/scenario_test_support.h"
#include "support/test_params.h"
#include "support/video_probe.h"

namespace stratosat {
namespace {

constexpr int kW = 640, kH = 360;

struct Rgb {
  int r, g, b;
};

Rgb Pixel(const std::vector<unsigned char>& img, int col, int row) {
  const size_t i = (static_cast<size_t>(row) * kW + col) * 3;
  return {img[i], img[i + 1], img[i + 2]};
}

// the overview's tether line: kTetherRgba's 0.95 grey (242), unlit and unfogged at the overview's
// 28 km; +-6 levels for the rasterizer's rounding keep out the labels' 255 white, the chord's 153
// grey and the lit geoms
bool IsTetherWhite(const Rgb& p) {
  return std::abs(p.r - 242) <= 6 && std::abs(p.g - 242) <= 6 && std::abs(p.b - 242) <= 6;
}

bool IsColour(const Rgb& p, const unsigned char rgb[3]) {
  return p.r == rgb[0] && p.g == rgb[1] && p.b == rgb[2];
}

template <typename Pred>
bool FoundNear(const std::vector<unsigned char>& img, double col, double row, int radius, Pred is) {
  for (int r = static_cast<int>(row) - radius; r <= static_cast<int>(row) + radius; ++r) {
    for (int c = static_cast<int>(col) - radius; c <= static_cast<int>(col) + radius; ++c) {
      if (r >= 0 && r < kH && c >= 0 && c < kW && is(Pixel(img, c, r))) return true;
    }
  }
  return false;
}

ChainSpec Spec(int n) {
  ChainSpec s;
  s.segments = n;
  return s;
}

// the chain hanging straight down from the paper's start: 1 km south, 35 km up
void Straight(ChainSim& chain) {
  State s;
  s.q << 0.0, 1000.0, -35000.0, 0.0, 0.0, 0.0;
  s.qd << 30.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  chain.SetStraightState(s);
}

// the segments at these absolute alpha and beta [rad] (their relative hinges the differences;
// the level hinges at the sums, chain_mjcf.h)
void Bend(ChainSim& chain, const std::vector<double>& alpha, const std::vector<double>& beta) {
  const mjModel* m = chain.model();
  mjData* d = chain.data();
  double prev_a = 0, prev_b = 0;
  for (size_t i = 0; i < alpha.size(); ++i) {
    const int ja = mj_name2id(m, mjOBJ_JOINT, ChainJointName(static_cast<int>(i), "alpha").c_str());
    const int jb = mj_name2id(m, mjOBJ_JOINT, ChainJointName(static_cast<int>(i), "beta").c_str());
    ASSERT_GE(ja, 0);
    ASSERT_GE(jb, 0);
    d->qpos[m->jnt_qposadr[ja]] = alpha[i] - prev_a;
    d->qpos[m->jnt_qposadr[jb]] = beta[i] - prev_b;
    prev_a = alpha[i];
    prev_b = beta[i];
  }
  const int la = mj_name2id(m, mjOBJ_JOINT, mjcf_names::kLevelAlpha);
  const int lb = mj_name2id(m, mjOBJ_JOINT, mjcf_names::kLevelBeta);
  ASSERT_GE(la, 0);
  ASSERT_GE(lb, 0);
  d->qpos[m->jnt_qposadr[la]] = prev_a;
  d->qpos[m->jnt_qposadr[lb]] = prev_b;
}

// where the overview draws node i with the bow 10x (FrameStyle's default), computed here from
// the nodes by the definition of tether_bow.h: the chord point at the node's altitude plus 10
// times the node's offset from it; MuJoCo world frame
Vec3 DrawnNode(const std::vector<Vec3>& n, size_t i) {
  const Vec3& a = n.front();
  const Vec3& b = n.back();
  const double s = (n[i][2] - a[2]) / (b[2] - a[2]);
  Vec3 e;
  for (int k = 0; k < 3; ++k) {
    const double c = a[k] + s * (b[k] - a[k]);
    e[k] = c + 10.0 * (n[i][k] - c);
  }
  return PaperToWorld(e);
}

class SegmentedRenderTest : public testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(SegmentedRenderTest, TetherIsDrawnThroughItsExaggeratedNodesAndThePanelShowsTheOffsets) {
  const Params& p = PaperParams();
  ChainSim chain(p, Spec(4), 0.1);
  Straight(chain);
  const ModelPtr display = ChainDisplayModel(p, chain.spec(), chain.model());
  FrameRenderer r(display.get(), kW, kH);
  auto render = [&](std::vector<unsigned char>& img) {
    Overlay o;
    o.y = 1000;
    o.y_d = 1000;
    o.tether_P = chain.NodePositions();
    o.top_tension = 1095;
    r.Render(chain.data(), o, img);
    return o.tether_P;
  };
  std::vector<unsigned char> straight, bowed;
  const std::vector<Vec3> n0 = render(straight);
  double c0 = 0, r0 = 0;
  const Vec3 m0 = DrawnNode(n0, 2);
  ASSERT_TRUE(r.Project(FrameRenderer::kOverview, m0.data(), &c0, &r0));
  mjrRect plot0;
  double scale0 = 0;
  ASSERT_TRUE(r.BowPlot(&plot0, &scale0));
  EXPECT_EQ(scale0, 10);  // straight: the least scale

  // bowed: the middle node 150 m west (alpha > 0 tilts a segment west, mjcf_builder.h) and
  // 37.5 m north (beta < 0) of the chord; the sail back under the balloon
  const double a = 0.02, b = -0.01;
  Bend(chain, {a, a, -a, -a}, {b, 0, 0, -b});
  const std::vector<Vec3> n1 = render(bowed);
  const TetherBow bow = ComputeTetherBow(n1);
  std::printf("middle node offset east %.1f m, north %.1f m (largest %.1f m)\n", bow.east[2],
              bow.north[2], bow.max_offset);
  ASSERT_LT(bow.east[2], -100);  // the shape the test means to draw
  ASSERT_GT(bow.north[2], 20);
  double c1 = 0, r1 = 0;
  const Vec3 m1 = DrawnNode(n1, 2);
  ASSERT_TRUE(r.Project(FrameRenderer::kOverview, m1.data(), &c1, &r1));
  std::printf("middle node drawn at pixel (%.1f, %.1f) straight, (%.1f, %.1f) bowed\n", c0, r0, c1,
              r1);
  // 1.5 km west and 0.4 km north drawn, seen from 28 km: some 20 pixels to the left
  EXPECT_LT(c1, c0 - 10);

  // the line where the exaggerated middle node projects (a pixel of rounding either way, and the
  // 3-pixel line width), in each frame; and not there before the tether bowed
  EXPECT_TRUE(FoundNear(straight, c0, r0, 2, IsTetherWhite)) << c0 << ", " << r0;
  EXPECT_TRUE(FoundNear(bowed, c1, r1, 2, IsTetherWhite)) << c1 << ", " << r1;
  EXPECT_FALSE(FoundNear(straight, c1, r1, 2, IsTetherWhite));
  // and along the tether between the nodes: the middle of the drawn segment from node 1 to 2
  const Vec3 q1 = DrawnNode(n1, 1);
  const double mid[3] = {0.5 * (q1[0] + m1[0]), 0.5 * (q1[1] + m1[1]), 0.5 * (q1[2] + m1[2])};
  double cm = 0, rm = 0;
  ASSERT_TRUE(r.Project(FrameRenderer::kOverview, mid, &cm, &rm));
  EXPECT_TRUE(FoundNear(bowed, cm, rm, 2, IsTetherWhite)) << cm << ", " << rm;

  // the panel at true scale: the middle node's east and north offsets where the panel's mapping
  // puts them (painted by the CPU in these colours exactly; 1 pixel: the line's squares start at
  // the floor of the point)
  mjrRect plot;
  double scale = 0;
  ASSERT_TRUE(r.BowPlot(&plot, &scale));
  EXPECT_EQ(scale, 200);  // the round figure above the largest offset
  double x = 0, y = 0;
  BowPanelPixel(plot, bow, scale, bow.east[2], bow.altitude[2], &x, &y);
  EXPECT_TRUE(
      FoundNear(bowed, x, kH - 1 - y, 1, [](const Rgb& q) { return IsColour(q, kBowEastRgb); }))
      << x << ", " << y;
  BowPanelPixel(plot, bow, scale, bow.north[2], bow.altitude[2], &x, &y);
  EXPECT_TRUE(
      FoundNear(bowed, x, kH - 1 - y, 1, [](const Rgb& q) { return IsColour(q, kBowNorthRgb); }))
      << x << ", " << y;
  // before, at 10 m: the east curve on the chord line at mid-altitude
  const TetherBow bow0 = ComputeTetherBow(n0);
  BowPanelPixel(plot0, bow0, scale0, 0.0, bow0.altitude[2], &x, &y);
  EXPECT_TRUE(
      FoundNear(straight, x, kH - 1 - y, 1, [](const Rgb& q) { return IsColour(q, kBowEastRgb); }));
}

TEST_F(SegmentedRenderTest, RigidFramesHaveNeitherPanelNorCurvedTether) {
  const Params& p = PaperParams();
  EngineSim sim(p, 0.1);
  State s;
  s.q << 0.0, 1000.0, -35000.0, 0.01, 0.01, 0.0;
  sim.SetState(s);
  FrameRenderer r(sim.model(), kW, kH);
  std::vector<unsigned char> plain, two_nodes;
  Overlay o;
  r.Render(sim.data(), o, plain);
  mjrRect plot;
  double scale = 0;
  EXPECT_FALSE(r.BowPlot(&plot, &scale));
  // two nodes are the rigid rod: the same frame (the ground track gained nothing: same state)
  const int bb = mj_name2id(sim.model(), mjOBJ_BODY, "balloon");
  const int bs = mj_name2id(sim.model(), mjOBJ_BODY, "sail");
  Vec3 rb, rs;
  WorldToPaper(sim.data()->xpos + 3 * bb, rb.data());
  WorldToPaper(sim.data()->xpos + 3 * bs, rs.data());
  o.tether_P = {rb, rs};
  r.Render(sim.data(), o, two_nodes);
  EXPECT_FALSE(r.BowPlot(&plot, &scale));
  EXPECT_EQ(plain, two_nodes);
}

TEST_F(SegmentedRenderTest, SmallFramesLeaveThePanelOut) {
  const Params& p = PaperParams();
  ChainSim chain(p, Spec(3), 0.1);
  Straight(chain);
  const ModelPtr display = ChainDisplayModel(p, chain.spec(), chain.model());
  Overlay o;
  o.tether_P = chain.NodePositions();
  std::vector<unsigned char> img;
  mjrRect plot;
  double scale = 0;
  // the panel needs room for its title, labels and a plot of three text rows (frame_renderer.h)
  for (const auto& [w, h] : {std::pair<int, int>{320, 240}, {480, 270}, {640, 360}, {1280, 720}}) {
    FrameRenderer r(display.get(), w, h);
    r.Render(chain.data(), o, img);
    EXPECT_EQ(img.size(), static_cast<size_t>(w) * h * 3);
    const bool has = r.BowPlot(&plot, &scale);
    std::printf("%dx%d: %s\n", w, h, has ? "panel" : "no panel");
    if (w == 320) {
      EXPECT_FALSE(has);
    } else if (w >= 640) {
      EXPECT_TRUE(has);
    }
  }
}

TEST_F(SegmentedRenderTest, ShortClosedLoopRunMakesAnMp4) {
  if (FindProgram("ffmpeg").empty() || FindProgram("ffprobe").empty()) {
    GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  }
  // the paper's orbit change with 20 segments, cut to 200 s: 2000 steps of the chain
  Scenario sc = LoadScenario(std::string(STRATOSAT_SOURCE_DIR) +
                             "/scenarios/paper_orbit_change_segments20.toml");
  sc.duration = 200.0;
  ScenarioRun run(sc);
  ChainSim* chain = run.chain();
  ASSERT_NE(chain, nullptr);
  const ModelPtr display = ChainDisplayModel(sc.params, chain->spec(), chain->model());
  auto advance = [&](double t) {
    while (!run.done() && run.time() < t - 0.5 * sc.dt) run.Step();
  };
  const RenderSource src = ChainRenderSource(*chain, display.get(), advance,
                                             [&sc](double t) { return sc.trajectory.Eval(t)[0]; });
  const std::filesystem::path dir = TempDir("segmented_render");
  RenderOptions o;
  o.out = (dir / "chain.mp4").string();
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  o.speed = 40;  // 4 s of simulated time per frame: 50 frames
  o.progress = false;
  std::vector<double> times;
  o.on_frame = [&](int, double t, const std::vector<unsigned char>& rgb) {
    EXPECT_EQ(rgb.size(), 320u * 240u * 3u);
    times.push_back(t);
  };
  const RenderStats st = RenderRun(src, sc.duration, o);
  EXPECT_EQ(st.frames, 50);
  ASSERT_EQ(times.size(), 50u);
  // each frame at its time to the step's rounding (0.1 s steps summed in double)
  for (size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 4.0 * k, 1e-9) << k;
  EXPECT_NEAR(run.time(), 196.0, 1e-9);  // the last frame's time: the run stepped no further
  int frames = 0, w = 0, h = 0;
  ASSERT_TRUE(ProbeVideo(o.out, &frames, &w, &h));
  EXPECT_EQ(frames, 50);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  std::printf("50 frames: simulate %.2f s, render %.2f s, wall %.2f s\n", st.simulate_s,
              st.render_s, st.wall_s);
  std::filesystem::remove_all(dir);
}

TEST_F(SegmentedRenderTest, SourceWithoutItsPartsIsRefused) {
  const std::filesystem::path dir = TempDir("segmented_render");
  RenderOptions o;
  o.out = (dir / "none.mp4").string();
  RenderSource empty;
  EXPECT_THROW(RenderRun(empty, 10.0, o), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
