// The segmented tether's model as the video draws it (frame_renderer.h).
//
// ChainSim's MJCF (mujoco/chain_mjcf.h) is made for simulating: it has no ground, no boom on the
// sail, no rudder hinge site, and MuJoCo's default headlight. The video draws the chain's state
// (its qpos) in a copy of that MJCF with the rigid model's display parts added (mjcf_builder.cc,
// the same parameters): its <visual> settings, its ground texture, material and plane, and the
// sail body's geoms and sites the chain's sail lacks (boom, rudder_hinge). Both videos then look
// alike, and what is added moves nothing: no joint, no mass (geoms carry none, inertiafromgeom is
// false), no contact (disabled). The result is checked to have the chain model's joints, bodies
// and kinematic tree exactly, so the chain's qpos means the same in it.
#ifndef STRATOSAT_RENDER_CHAIN_DISPLAY_H_
#define STRATOSAT_RENDER_CHAIN_DISPLAY_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <vector>

#include "model/params.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/chain_sim.h"
#include "mujoco/mjcf_load.h"
#include "render/render_run.h"

namespace stratosat {

// The display model of BuildChainMjcf(p, spec) (ChainSim's own model). chain: the model the
// simulation runs (ChainSim::model()); std::logic_error when the display model's joints, bodies,
// body frames or sizes (nq, nv, nu, na) differ from it (the chain's MJCF changed in a way this
// file does not know), or when an MJCF lacks the parts named above.
ModelPtr ChainDisplayModel(const Params& p, const ChainSpec& spec, const mjModel* chain);

// RenderRun's source for chain drawn in display (ChainDisplayModel of chain's model; both must
// outlive the source): time chain.time(), advance as given (it steps chain, e.g. through its
// ScenarioRun), and the overlay of the current state: t, the chord observation's y and psi
// (ChainSim::Observe), y_d(t) (NaN or an empty function: no desired orbit), delta, the nodes
// (ChainSim::NodePositions) and the top tension (ChainSim::TopTension). None of these readings
// changes the simulation (tests/render/chain_render_test.cc).
RenderSource ChainRenderSource(ChainSim& chain, const mjModel* display,
                               std::function<void(double)> advance,
                               std::function<double(double)> y_d);

// the overlay of a segmented tether at time t [s], from either engine: the chord observation's
// y and psi, y_d(t) (an empty function: none), the deflection delta, the nodes and the top tension
Overlay SegmentedOverlay(double t, const State& chord, const std::function<double(double)>& y_d,
                         double delta, std::vector<Vec3> nodes, double top_tension);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_CHAIN_DISPLAY_H_
