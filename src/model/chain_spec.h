// The options of a segmented (flexible) tether, and the tether's cross-section for its inertia: what both of its engines take, MuJoCo's
// (mujoco/chain_sim.h, its MJCF mujoco/chain_mjcf.h) and the analytic one
// (analytic/chain_dynamics.h).
#ifndef STRATOSAT_MODEL_CHAIN_SPEC_H_
#define STRATOSAT_MODEL_CHAIN_SPEC_H_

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

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_CHAIN_SPEC_H_
