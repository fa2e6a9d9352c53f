// The analytic engines drawn in MuJoCo's models (render/analytic_display.h): the analytic chain's
// state set into the chain's display model is MuJoCo's own chain state of the same run (joint by
// joint, body by body), the rigid analytic state is EngineSim's, the overlay's readings leave the
// run as it was, and the videos of the two engines are the same pictures.
#include "render/analytic_display.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/environment.h"
#include "io/scenario.h"
#include "model/frames.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/chain_sim.h"
#include "mujoco/engine_sim.h"
#include "mujoco/mjcf_builder.h"
#include "render/chain_display.h"
#include "render/render_run.h"
#include "render/video_encoder.h"
#include "sim/scenario_run.h"
#include "support/scenario_test_support.h"
#include "support/test_params.h"
#include "support/video_probe.h"

namespace stratosat {
namespace {

Scenario Segments20(double duration) {
  Scenario sc = LoadScenario(std::string(STRATOSAT_SOURCE_DIR) +
                             "/scenarios/paper_orbit_change_segments20.toml");
  sc.duration = duration;
  return sc;
}

// the scenario's chain as ScenarioRun builds the analytic one (inextensible)
ChainSpec Spec(const Scenario& sc) {
  ChainSpec s;
  s.segments = sc.tether_model.segments;
  return s;
}

void RunTo(ScenarioRun& run, double t) {
  while (!run.done() && run.time() < t - 0.5 * run.scenario().dt) run.Step();
}

double MaxAbs(const mjtNum* a, const mjtNum* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

TEST(AnalyticDisplay, ChainStateIsMujocosChainStateOfTheSameRun) {
  // the paper's orbit change with 20 segments, closed loop, both engines to 600 s: the tether
  // bent and swinging a little, the sail yawed
  const Scenario sc = Segments20(600.0);
  ScenarioRun mj(sc, "mujoco"), an(sc, "analytic");
  RunTo(mj, 600.0);
  RunTo(an, 600.0);
  ASSERT_NE(mj.chain(), nullptr);
  ASSERT_NE(an.analytic_chain(), nullptr);
  AnalyticChainDisplay display(sc.params, mj.chain()->spec());
  display.Show(*an.analytic_chain());
  const mjModel* m = display.model();
  const mjData* d = display.data();
  const mjData* dm = mj.chain()->data();
  ASSERT_EQ(m->nq, mj.chain()->model()->nq);
  ASSERT_EQ(m->nv, mj.chain()->model()->nv);
  // every joint: the chain's (balloon slides, segment hinges) and the sail's three hinges
  const int sail_jnt[3] = {mj_name2id(m, mjOBJ_JOINT, mjcf_names::kLevelBeta),
                           mj_name2id(m, mjOBJ_JOINT, mjcf_names::kLevelAlpha),
                           mj_name2id(m, mjOBJ_JOINT, mjcf_names::kYaw)};
  double dq_slide = 0, dq_hinge = 0, dq_sail = 0, dv = 0;
  for (int j = 0; j < m->njnt; ++j) {
    const double e = std::fabs(d->qpos[m->jnt_qposadr[j]] - dm->qpos[m->jnt_qposadr[j]]);
    const bool sail_hinge = j == sail_jnt[0] || j == sail_jnt[1] || j == sail_jnt[2];
    double& worst = sail_hinge ? dq_sail : m->jnt_type[j] == mjJNT_SLIDE ? dq_slide : dq_hinge;
    worst = std::max(worst, e);
    dv = std::max(dv, std::fabs(d->qvel[m->jnt_dofadr[j]] - dm->qvel[m->jnt_dofadr[j]]));
  }
  // bodies: MuJoCo's chain's qpos in the display model against the analytic pose
  DataPtr dk(mj_makeData(m));
  mju_copy(dk->qpos, dm->qpos, m->nq);
  mj_kinematics(m, dk.get());
  double dx = 0, dR = 0;
  for (int b = 1; b < m->nbody; ++b) {
    dx = std::max(dx, MaxAbs(d->xpos + 3 * b, dk->xpos + 3 * b, 3));
    dR = std::max(dR, MaxAbs(d->xmat + 9 * b, dk->xmat + 9 * b, 9));
  }
  // the sails' tilts: the horizontal part of the sail's vertical axis (xmat's third column; acos
  // of its vertical part would round a tilt below 1e-8 rad to 0)
  const int sail_body = mj_name2id(m, mjOBJ_BODY, mjcf_names::kSail);
  auto tilt_of = [sail_body](const mjData* x) {
    const mjtNum* R = x->xmat + 9 * sail_body;
    return std::hypot(R[2], R[5]);
  };
  const double tilt = tilt_of(dk.get());
  std::printf(
      "t = 600 s, analytic pose against MuJoCo's chain: balloon %.3g m, hinges %.3g rad, "
      "sail hinges %.3g rad (MuJoCo's sail tilted %.3g rad), rates %.3g, bodies %.3g m, "
      "orientations %.3g\n",
      dq_slide, dq_hinge, dq_sail, tilt, dv, dx, dR);
  // the two engines' states agree to ~1e-10 m over a run (README, "Flexible tether": 2.2e-10 m in
  // 2000 s, 3.5e-12 m at 5000 s of this scenario); measured here: 3.6e-12 m, 1.5e-14 rad, 3.4e-14
  // (rates), 7.3e-12 m (bodies 15 km below). The bounds leave 100 times that: a pose off by a
  // convention (a sign, an axis, the heading's 2 pi) would be 1e-3 .. 6
  EXPECT_LT(dq_slide, 1e-9);
  EXPECT_LT(dq_hinge, 1e-12);
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(dx, 1e-9);
  // the sail's hinges: the pose is level by (D1), MuJoCo's sail only to its rounding, which
  // accumulates (measured 2.1e-12 rad here, its tilt 2.1e-12 rad; README: 1.5e-8 rad in 300 s of
  // a swinging chain): the gap is MuJoCo's tilt, bounded at its README figure, and so are the
  // orientations, the sail's the largest (1e-8 rad on a 3 m sail is 3e-8 m, no pixel)
  EXPECT_LT(dq_sail, tilt + 1e-12);
  EXPECT_LT(dq_sail, 1e-8);
  EXPECT_LT(dR, 1e-8);
  // the analytic chain's nodes are where the display puts the bodies (paper frame)
  const std::vector<Vec3> nodes = an.analytic_chain()->NodePositions();
  double dn = 0;
  for (int i = 0; i < sc.tether_model.segments; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, ChainSegmentName(i).c_str());
    ASSERT_GE(b, 0);
    const Vec3 r = WorldToPaper(Vec3{d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]});
    for (int k = 0; k < 3; ++k) dn = std::max(dn, std::fabs(r[k] - nodes[i][k]));
  }
  // two computations of the same points, 35 km from the origin: rounding (measured 7e-12 m)
  EXPECT_LT(dn, 1e-9);
  // the posed sail level (measured 3e-21 rad: (D1) leaves the rounding of 20 rotations)
  EXPECT_LT(tilt_of(d), 1e-15);
  EXPECT_EQ(d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, mjcf_names::kRudder)],
            an.analytic_chain()->Delta());
  EXPECT_EQ(d->time, an.time());
}

TEST(AnalyticDisplay, BentYawedChainIsDrawnAtItsNodesLevelWithItsHeading) {
  // a state far from the hanging chain: every relative hinge 0.05 .. 0.2 rad, the sail yawed
  // 1.2 rad and turning; the pose checked against the analytic chain's own kinematics
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 5;
  AnalyticChain chain(p, spec, 0.1, Environment::Paper(p, State()));
  const int n = 3 + 2 * spec.segments + 1;
  Eigen::VectorXd q(n), qd(n);
  q[0] = 250.0;
  q[1] = 800.0;
  q[2] = -35020.0;
  qd[0] = 31.0;
  qd[1] = -0.4;
  qd[2] = 0.2;
  for (int k = 3; k < n - 1; ++k) {
    q[k] = (k % 2 ? 1.0 : -1.0) * (0.05 + 0.03 * (k - 3) / 2);
    qd[k] = 1e-3 * std::sin(1.0 + k);
  }
  q[n - 1] = 1.2;
  qd[n - 1] = 0.03;
  chain.SetState(q, qd, 40.0);
  AnalyticChainDisplay display(p, spec);
  display.Show(chain);
  const mjModel* m = display.model();
  const mjData* d = display.data();
  // nodes: segment i's body at node i, the sail at node N = O_S (paper frame)
  const std::vector<Vec3> nodes = chain.NodePositions();
  double dn = 0;
  for (int i = 0; i <= spec.segments; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY,
                             i < spec.segments ? ChainSegmentName(i).c_str() : mjcf_names::kSail);
    ASSERT_GE(b, 0);
    const Vec3 r = WorldToPaper(Vec3{d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]});
    for (int k = 0; k < 3; ++k) dn = std::max(dn, std::fabs(r[k] - nodes[i][k]));
  }
  // the sail: level, heading psi, turning about the vertical at psi' (paper z down: world -psi')
  const int sail = mj_name2id(m, mjOBJ_BODY, mjcf_names::kSail);
  const mjtNum* R = d->xmat + 9 * sail;
  const double tilt = std::hypot(R[2], R[5]);
  double x_P[3];
  const double x_W[3] = {R[0], R[3], R[6]};
  WorldToPaper(x_W, x_P);
  const double heading = std::atan2(x_P[1], x_P[0]);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, sail, vel, 0);
  const double dw = std::max({std::fabs(vel[0]), std::fabs(vel[1]), std::fabs(vel[2] + qd[n - 1])});
  std::printf(
      "bent chain: nodes %.3g m, sail tilt %.3g rad, heading - psi %.3g rad, "
      "angular velocity %.3g rad/s off\n",
      dn, tilt, heading - q[n - 1], dw);
  // rounding at 35 km (positions) and through 5 rotations (angles), measured 1.8e-12 m,
  // 1.8e-16 rad, 0 rad, 6e-20 rad/s; a wrong sign or axis would be 1 .. 1e3 m or 0.1 .. 2 rad off
  EXPECT_LT(dn, 1e-9);
  EXPECT_LT(tilt, 1e-14);
  EXPECT_LT(std::fabs(heading - q[n - 1]), 1e-14);
  EXPECT_LT(dw, 1e-15);
}

TEST(AnalyticDisplay, RigidStateIsEngineSimsState) {
  const Params& p = PaperParams();
  State s;
  s.q << 120.0, 950.0, -35010.0, 0.03, -0.02, 0.4;
  s.qd << 30.0, -0.5, 0.1, 1e-3, -2e-3, 0.01;
  EngineSim sim(p, 0.1);
  sim.SetState(s, 12.5);
  RigidDisplay display(p);
  display.SetState(s, 12.5, 0.07);
  const mjModel* m = display.model();
  const mjData* d = display.data();
  ASSERT_EQ(m->nq, sim.model()->nq);
  // the same joints written the same way: equal to the last bit
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], sim.data()->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(d->qvel[i], sim.data()->qvel[i]) << i;
  for (int i = 0; i < 3 * m->nbody; ++i) EXPECT_EQ(d->xpos[i], sim.data()->xpos[i]) << i;
  EXPECT_EQ(d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, mjcf_names::kRudder)], 0.07);
  EXPECT_EQ(d->time, 12.5);
}

TEST(AnalyticDisplay, DrawsAStretchingChainAtItsNodes) {
  // an extensible chain (EA = 7.85e4 N): the slides drawn from the analytic q, every node where
  // the analytic chain puts it, the sail level
  const Params& p = PaperParams();
  ChainSpec spec;
  spec.segments = 4;
  spec.EA = 7.85e4;
  spec.stretch_damping_ratio = 0.1;
  State s;
  s.q << 0, 1000, -35000, 0.02, -0.01, 0.3;
  s.qd << 30, 0, 0, 1e-3, 0, 0.01;
  AnalyticChain chain(p, spec, 0.1, Environment::Paper(p, s));
  chain.SetStraightState(s);
  for (int k = 0; k < 300; ++k) chain.Step(0.02);
  AnalyticChainDisplay display(p, spec);
  display.Show(chain);
  const mjModel* m = display.model();
  const mjData* d = display.data();
  const std::vector<Vec3> nodes = chain.NodePositions();
  double worst = 0;
  for (int i = 1; i < spec.segments; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, ChainSegmentName(i).c_str());
    ASSERT_GE(b, 0);
    double r[3];
    WorldToPaper(d->xpos + 3 * b, r);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(r[c] - nodes[i][c]));
  }
  const int sail = mj_name2id(m, mjOBJ_BODY, mjcf_names::kSail);
  double r[3];
  WorldToPaper(d->xpos + 3 * sail, r);
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(r[c] - nodes.back()[c]));
  std::printf("extensible chain drawn: worst node %.3g m, stretch of seg0 %.4f m\n", worst,
              chain.q()[chain.dynamics().StretchIndex(0)]);
  // positions of 3.5e4 m from two kinematics (MuJoCo's and chain_dynamics.h's): rounding
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(chain.q()[chain.dynamics().StretchIndex(0)], 10.0);  // the slides are open
  EXPECT_NEAR(d->xmat[9 * sail + 8], 1.0, 1e-12);  // level: the sail's z axis vertical
}

TEST(AnalyticDisplay, RefusesWhatItCannotDraw) {
  const Params& p = PaperParams();
  ChainSpec fixed;
  fixed.segments = 3;
  fixed.fixed_balloon = true;
  EXPECT_THROW(AnalyticChainDisplay(p, fixed), std::invalid_argument);
  ChainSpec spec;
  spec.segments = 3;
  AnalyticChainDisplay display(p, spec);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + 2 * 4 + 1);  // 4 segments' worth
  EXPECT_THROW(display.SetState(q, q, 0.0, 0.0), std::invalid_argument);
  RigidDisplay rigid(p);
  EXPECT_THROW(PaperStateRenderSource(rigid, nullptr, nullptr, nullptr, nullptr, nullptr),
               std::invalid_argument);
}

TEST(AnalyticDisplay, OverlayReadingsDoNotChangeTheRun) {
  // two runs of the same chain; one is read (overlay, and the display set) after every step
  const Scenario sc = Segments20(100.0);
  ScenarioRun read(sc, "analytic"), quiet(sc, "analytic");
  AnalyticChainDisplay display(sc.params, Spec(sc));
  const RenderSource src = AnalyticChainRenderSource(
      *read.analytic_chain(), display, [&](double t) { RunTo(read, t); },
      [&sc](double t) { return sc.trajectory.Eval(t)[0]; });
  for (int k = 1; k <= 10; ++k) {
    src.advance(10.0 * k);
    const Overlay o = src.overlay();
    EXPECT_EQ(o.tether_P.size(), 21u);
    EXPECT_GT(o.top_tension, 0);
    EXPECT_EQ(o.t, 10.0 * k);
    RunTo(quiet, 10.0 * k);
  }
  // to the last bit
  EXPECT_EQ(read.analytic_chain()->q(), quiet.analytic_chain()->q());
  EXPECT_EQ(read.analytic_chain()->qd(), quiet.analytic_chain()->qd());
}

// a video of run (its engine's source, rendered at 320x240, 50 frames in 200 s) with its frames
struct Video {
  RenderStats stats;
  std::vector<std::vector<unsigned char>> frames;
  std::string path;
};

Video Render(ScenarioRun& run, const std::filesystem::path& dir) {
  const Scenario& sc = run.scenario();
  auto advance = [&run](double t) { RunTo(run, t); };
  const auto y_d = [&sc](double t) { return sc.trajectory.Eval(t)[0]; };
  ModelPtr chain_display;
  std::unique_ptr<AnalyticChainDisplay> achain_display;
  std::unique_ptr<RigidDisplay> rigid_display;
  double last_delta = 0;
  RenderSource src;
  if (run.chain()) {
    chain_display = ChainDisplayModel(sc.params, run.chain()->spec(), run.chain()->model());
    src = ChainRenderSource(*run.chain(), chain_display.get(), advance, y_d);
  } else if (run.analytic_chain()) {
    achain_display = std::make_unique<AnalyticChainDisplay>(sc.params, Spec(sc));
    src = AnalyticChainRenderSource(*run.analytic_chain(), *achain_display, advance, y_d);
  } else if (run.engine()) {
    // the rigid MuJoCo engine as RenderRun(EngineSim&, ...) draws it (stratosat render)
    EngineSim& sim = *run.engine();
    src.model = sim.model();
    src.data = sim.data();
    src.time = [&run] { return run.time(); };
    src.advance = advance;
    src.overlay = [&] {
      const State s = sim.GetState();
      Overlay o;
      o.t = run.time();
      o.y = s.q[kY];
      o.y_d = y_d(o.t);
      o.delta = sim.Delta();
      o.psi = s.q[kPsi];
      return o;
    };
  } else {
    rigid_display = std::make_unique<RigidDisplay>(sc.params, sc.mjcf_path);
    src = PaperStateRenderSource(
        *rigid_display, [&run] { return run.time(); }, [&run] { return run.state(); },
        [&last_delta] { return last_delta; },
        [&](double t) {
          while (!run.done() && run.time() < t - 0.5 * sc.dt) last_delta = run.Step().delta;
        },
        y_d);
  }
  Video v;
  v.path = (dir / (run.engine_name() + (run.segmented() ? "_chain" : "_rigid") + ".mp4")).string();
  RenderOptions o;
  o.out = v.path;
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  o.speed = 40;  // 4 s of simulated time per frame: 50 frames
  o.progress = false;
  o.style.wind_balloon = sc.params.V35;
  o.style.wind_sail = sc.params.V20;
  o.on_frame = [&v](int, double, const std::vector<unsigned char>& rgb) {
    v.frames.push_back(rgb);
  };
  v.stats = RenderRun(src, sc.duration, o);
  return v;
}

// pixels of b that differ from a's in any channel, per frame
std::vector<int> DifferingPixels(const Video& a, const Video& b) {
  std::vector<int> n;
  for (size_t k = 0; k < std::min(a.frames.size(), b.frames.size()); ++k) {
    int c = 0;
    for (size_t i = 0; i + 2 < a.frames[k].size(); i += 3) {
      c += a.frames[k][i] != b.frames[k][i] || a.frames[k][i + 1] != b.frames[k][i + 1] ||
           a.frames[k][i + 2] != b.frames[k][i + 2];
    }
    n.push_back(c);
  }
  return n;
}

class AnalyticVideoTest : public testing::Test {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");
    if (FindProgram("ffmpeg").empty() || FindProgram("ffprobe").empty()) {
      GTEST_SKIP() << "ffmpeg/ffprobe not installed";
    }
  }
};

// The allowed difference between the two engines' frames. The states agree to ~1e-11 m and
// 1e-15 rad (ChainStateIsMujocosChainStateOfTheSameRun), far below a pixel (the close-ups' ~1 cm)
// and below the float the rasterizer gets: a pixel changes only where an edge lies exactly on a
// pixel's sample boundary. One does: the sail inset turns with psi, so the boom lies along a pixel
// row, and once MuJoCo's sail has drifted from level (2e-12 rad at 600 s, above; the analytic pose
// is level) a row of its edge can be drawn in other shades. Measured here: no pixel differs in
// any frame, the MP4s byte-identical. In the whole 10000 s video at 1280x720 (`render_frames
// --raw` of both engines): frames up to 534 (t = 4450 s) identical, then 101 of 1200 differ, at
// most 1003 pixels (0.11%; by up to 6 levels on the boom, and in the right-hand close-ups and
// the shape panel once the states part by 1e-7 m after 5000 s, README). Allowed: 0.2% of the
// frame.
constexpr int kAllowedPixels = 320 * 240 / 500;

void ExpectSameVideo(const Video& mujoco, const Video& analytic) {
  ASSERT_EQ(mujoco.frames.size(), 50u);
  ASSERT_EQ(analytic.frames.size(), 50u);
  const std::vector<int> diff = DifferingPixels(mujoco, analytic);
  int worst = 0, total = 0;
  for (size_t k = 0; k < diff.size(); ++k) {
    EXPECT_LE(diff[k], kAllowedPixels) << "frame " << k;
    worst = std::max(worst, diff[k]);
    total += diff[k];
  }
  std::printf(
      "frames of the two engines: %d pixels differ in all (most in one frame %d of %d); "
      "MP4s %s; simulate %.2f s (MuJoCo) / %.2f s (analytic)\n",
      total, worst, 320 * 240,
      ReadText(mujoco.path) == ReadText(analytic.path) ? "byte-identical" : "differ",
      mujoco.stats.simulate_s, analytic.stats.simulate_s);
  int frames = 0, w = 0, h = 0;
  ASSERT_TRUE(ProbeVideo(analytic.path, &frames, &w, &h));
  EXPECT_EQ(frames, 50);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  // the overlay is drawn: the frames change over the run (the clock, the balloon's track)
  EXPECT_NE(analytic.frames.front(), analytic.frames.back());
}

TEST_F(AnalyticVideoTest, SegmentedVideoOfTheAnalyticChainIsMujocos) {
  const Scenario sc = Segments20(200.0);  // 2000 steps of 20 segments
  const std::filesystem::path dir = TempDir("analytic_video");
  ScenarioRun mj(sc, "mujoco"), an(sc, "analytic");
  const Video a = Render(mj, dir), b = Render(an, dir);
  ExpectSameVideo(a, b);
  std::filesystem::remove_all(dir);
}

TEST_F(AnalyticVideoTest, RigidVideoOfTheAnalyticModelIsMujocos) {
  Scenario sc = LoadScenario(PaperScenarioPath());
  sc.duration = 200.0;
  const std::filesystem::path dir = TempDir("analytic_video");
  ScenarioRun mj(sc, "mujoco"), an(sc, "analytic");
  ASSERT_EQ(an.engine(), nullptr);
  const Video a = Render(mj, dir), b = Render(an, dir);
  ExpectSameVideo(a, b);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
