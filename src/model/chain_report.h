// What the engines of a segmented tether (mujoco/chain_sim.h, analytic/analytic_chain.h) apply and
// report: the loads they can switch, and the loads and the tension at one instant.
#ifndef STRATOSAT_MODEL_CHAIN_REPORT_H_
#define STRATOSAT_MODEL_CHAIN_REPORT_H_

#include "model/aero.h"
#include "model/frames.h"
#include "model/surroundings.h"

namespace stratosat {

// which loads a chain engine applies (bits)
enum ChainLoads : unsigned {
  kChainGravityBuoyancy = 1u,  // weights and buoyancy
  kChainBodyAero = 2u,         // balloon drag and sail side force
  kChainRudder = 4u,           // rudder force
  kChainTetherDrag = 8u,       // the segments' drag
  kChainAllLoads = 15u,
};

// the loads and the tension at one instant
struct ChainReport {
  double t = 0;            // [s]
  Surroundings air;        // at balloon, chord midpoint and sail
  AeroLoads aero;          // balloon, sail and rudder loads at the current delta
  Vec3 tether_drag{};      // sum of the segments' drag, paper frame [N]
  Vec3 sail_P{};           // O_S [m]
  double top_tension = 0;  // [N]
};

}  // namespace stratosat

#endif  // STRATOSAT_MODEL_CHAIN_REPORT_H_
