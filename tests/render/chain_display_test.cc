// The segmented tether's display model and RenderRun source (render/chain_display.h): the rigid
// model's display parts added without changing the chain's kinematics, a chain it was not made
// for refused, and the overlay's readings leaving the simulation as it was.
#include "render/chain_display.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/scenario.h"
#include "mujoco/chain_sim.h"
#include "mujoco/mjcf_builder.h"
#include "mujoco/mjcf_load.h"
#include "sim/scenario_run.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

ChainSpec Spec(int n) {
  ChainSpec s;
  s.segments = n;
  return s;
}

TEST(ChainDisplay, AddsTheRigidDisplayPartsAndKeepsTheChainsKinematics) {
  const Params& p = PaperParams();
  ChainSim chain(p, Spec(5), 0.1);
  const ModelPtr display = ChainDisplayModel(p, chain.spec(), chain.model());
  const mjModel* c = chain.model();
  const mjModel* d = display.get();
  // what the video needs (frame_renderer.h) and the chain's own model lacks (today all of them;
  // whatever the chain's MJCF gains later is not doubled)
  int missing = 0;
  for (const char* name : {"ground", "boom"}) {
    EXPECT_GE(mj_name2id(d, mjOBJ_GEOM, name), 0) << name;
    missing += mj_name2id(c, mjOBJ_GEOM, name) < 0;
  }
  EXPECT_EQ(d->ngeom, c->ngeom + missing);  // one wing, one rudder, one of each segment
  const int site = mj_name2id(d, mjOBJ_SITE, "rudder_hinge");
  ASSERT_GE(site, 0);
  EXPECT_EQ(d->site_bodyid[site], mj_name2id(d, mjOBJ_BODY, mjcf_names::kSail));
  // the rigid model's headlight and hinge position
  const ModelPtr rigid = LoadMjcfText(BuildMjcf(p), "rigid");
  const int rsite = mj_name2id(rigid.get(), mjOBJ_SITE, "rudder_hinge");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(d->site_pos[3 * site + k], rigid->site_pos[3 * rsite + k]);
    EXPECT_EQ(d->vis.headlight.ambient[k], rigid->vis.headlight.ambient[k]);
    EXPECT_EQ(d->vis.headlight.diffuse[k], rigid->vis.headlight.diffuse[k]);
  }
  // the chain's qpos means the same in both: bend it everywhere, compare every body's pose
  mjData* dc = chain.data();
  DataPtr dd(mj_makeData(d));
  for (int i = 0; i < c->nq; ++i) dc->qpos[i] += 0.02 * std::sin(1.0 + 2.0 * i);
  mju_copy(dd->qpos, dc->qpos, c->nq);
  mj_kinematics(c, dc);
  mj_kinematics(d, dd.get());
  for (int b = 0; b < c->nbody; ++b) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(dd->xpos[3 * b + k], dc->xpos[3 * b + k]) << b;
    for (int k = 0; k < 9; ++k) EXPECT_EQ(dd->xmat[9 * b + k], dc->xmat[9 * b + k]) << b;
  }
}

TEST(ChainDisplay, RefusesAChainItWasNotMadeFor) {
  const Params& p = PaperParams();
  ChainSim four(p, Spec(4), 0.1);
  EXPECT_THROW(ChainDisplayModel(p, Spec(5), four.model()), std::logic_error);
  EXPECT_THROW(ChainDisplayModel(p, Spec(4), nullptr), std::logic_error);
  // other parameters move the bodies (another tether length): refused too
  Params longer = p;
  longer.l = p.l + 100;
  EXPECT_THROW(ChainDisplayModel(longer, Spec(4), four.model()), std::logic_error);
  EXPECT_NO_THROW(ChainDisplayModel(p, Spec(4), four.model()));
}

// the paper's orbit change with 20 segments, cut to `duration` [s]
Scenario SegmentedScenario(double duration) {
  Scenario sc = LoadScenario(std::string(STRATOSAT_SOURCE_DIR) +
                             "/scenarios/paper_orbit_change_segments20.toml");
  sc.duration = duration;
  return sc;
}

TEST(ChainDisplay, OverlayReadingsDoNotChangeTheRun) {
  // two closed-loop runs of 30 s; one reads the overlay every 2 s (as a video at its default speed
  // reads it every 8 s): their states stay equal to the last bit
  const Scenario sc = SegmentedScenario(30.0);
  ScenarioRun read(sc), plain(sc);
  ASSERT_NE(read.chain(), nullptr);
  const ModelPtr display =
      ChainDisplayModel(sc.params, read.chain()->spec(), read.chain()->model());
  const RenderSource src = ChainRenderSource(
      *read.chain(), display.get(), [](double) {},
      [&sc](double t) { return sc.trajectory.Eval(t)[0]; });
  int readings = 0;
  while (!read.done()) {
    read.Step();
    plain.Step();
    if (read.steps_taken() % 20 == 0) {
      const Overlay o = src.overlay();
      ++readings;
      // what the overlay holds: the chord's observation, the nodes from balloon to sail
      const State s = plain.chain()->Observe();
      EXPECT_EQ(o.y, s.q[kY]);
      EXPECT_EQ(o.psi, s.q[kPsi]);
      EXPECT_EQ(o.t, read.time());
      EXPECT_EQ(o.y_d, sc.trajectory.Eval(o.t)[0]);
      ASSERT_EQ(o.tether_P.size(), 21u);
      EXPECT_EQ(o.tether_P.back(), plain.chain()->SailPosition());
      // the tension at the top: the weight below the balloon to a few percent while the tether
      // hangs nearly still (the maneuver's first 30 s move it by centimetres per second)
      const double weight = sc.params.m_T * sc.params.g_T + sc.params.m_S * sc.params.g_S;
      EXPECT_NEAR(o.top_tension, weight, 0.05 * weight);
    }
  }
  EXPECT_EQ(readings, 15);
  const mjData* a = read.chain()->data();
  const mjData* b = plain.chain()->data();
  for (int i = 0; i < read.chain()->model()->nq; ++i) {
    EXPECT_EQ(a->qpos[i], b->qpos[i]) << i;
    EXPECT_EQ(a->qvel[i], b->qvel[i]) << i;
  }
  EXPECT_EQ(a->ctrl[0], b->ctrl[0]);
}

}  // namespace
}  // namespace stratosat
