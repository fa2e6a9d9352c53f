// The options of a segmented (flexible) tether, and the tether's cross-section for its inertia: what both of its engines take, MuJoCo's
// (mujoco/chain_sim.h, its MJCF mujoco/chain_mjcf.h) and the analytic one
// (analytic/chain_dynamics.h).
#ifndef STRATOSAT_MODEL_CHAIN_SPEC_H_
#define STRATOSAT_MODEL_CHAIN_SPEC_H_

#include "model/params.h"

namespace stratosat {

// the segmented tether's options
struct ChainSpec {
  int segments = 1;                  // N >= 1
  double EA = 0;                     // axial stiffness [N]; 0: inextensible
  double stretch_damping_ratio = 0;  // zeta of each segment's axial spring [-] (with EA)
  double hinge_damping = 0;          // damping of every relative hinge [N m s/rad] (tests)
  bool fixed_balloon = false;        // the balloon welded to the world (no slides; tests)
};

// radius of a tether's circular cross-section assumed for its (negligible) axial inertia [m], the
// rigid rod's (mujoco/mjcf_builder.h) and every segment's
inline constexpr double kTetherRadius = 0.005;

// most segments accepted (beyond this the transverse modes of a segment need steps far below the
// paper's 0.1 s)
inline constexpr int kMaxChainSegments = 1000;

// the static stretch of segment i (0 .. N-1) of an extensible chain hanging still [m]: its spring
// k = EA / L carries the weight below node i, m_T / N g_T (N - i) + m_S g_S (Table 1's gravities);
// 0 when inextensible. Both engines start an extensible tether there (SetStraightState).
inline double StaticStretch(const Params& p, const ChainSpec& spec, int i) {
  if (!(spec.EA > 0)) return 0.0;
  const int n = spec.segments;
  const double below = p.m_T / n * p.g_T * (n - i) + p.m_S * p.g_S;
  return below / (spec.EA / (p.l / n));
}

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_CHAIN_SPEC_H_
