// How far a segmented tether bows away from its chord, for the video (frame_renderer.h).
//
// The controller observes the chord, the straight line from the balloon r_B to the sail O_S
// (control/observation.h); the rigid rod is that chord. The bow of the tether is measured from it
// horizontally, at each node's own altitude: with the chord point at node i's altitude
//   c_i = r_B + s_i (O_S - r_B),   s_i = (z_i - z_B) / (z_S - z_B)   (paper z, down)
// the node's offset is d_i = r_i - c_i, whose vertical component is zero by construction, so d_i
// is east and north only, zero at both ends. (Our definition: a 15 km tether hangs within a few
// degrees of the vertical, where the horizontal offset at one altitude is the distance from the
// chord to within cos of the tilt, and it is what a plot of the shape against altitude shows.)
// The ends at one altitude (a tether lying flat, never in flight) have no such chord point: then
// s_i = i / N, the node's share of the chain, and d_i may have a vertical part.
// The overview draws node i at c_i + gain d_i (ExaggerateBow): the bow of tens to hundreds of
// metres over 15 km is a pixel or two at true scale; the balloon and the sail stay where they are.
#ifndef STRATOSAT_RENDER_TETHER_BOW_H_
#define STRATOSAT_RENDER_TETHER_BOW_H_

#include <vector>

#include "model/frames.h"

namespace stratosat {

struct TetherBow {
  // per node, from the balloon to the sail: offset d_i from the chord [m], east and north
  // (MuJoCo world x and y, frames.h), and the node's altitude [m]
  std::vector<double> east, north, altitude;
  double max_offset = 0;  // max_i |d_i| [m]
  int max_node = 0;       // the node where it is largest (0 when the tether is straight)
  double shortening = 0;  // length along the nodes - chord length [m] (0 for a straight tether)
  bool valid() const { return !east.empty(); }
};

// nodes_P: paper frame [m], balloon first, sail last. Empty (not valid()) for fewer than two nodes
// or a coordinate that is not finite.
TetherBow ComputeTetherBow(const std::vector<Vec3>& nodes_P);

// the nodes with their offsets from the chord multiplied by gain (paper frame); the input itself
// when ComputeTetherBow would not be valid
std::vector<Vec3> ExaggerateBow(const std::vector<Vec3>& nodes_P, double gain);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_TETHER_BOW_H_
