#include "render/tether_bow.h"

#include <algorithm>
#include <cmath>

namespace stratosat {

namespace {

// the chord points c_i of the nodes (tether_bow.h); false when there are none to compute
bool ChordPoints(const std::vector<Vec3>& r, std::vector<Vec3>* c) {
  const size_t n = r.size();
  if (n < 2) return false;
  for (const Vec3& p : r) {
    for (double v : p) {
      if (!std::isfinite(v)) return false;
    }
  }
  const Vec3& a = r.front();
  const Vec3& b = r.back();
  const Vec3 ab = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = std::sqrt(ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
  // ends at one altitude to rounding (relative to the chord, at least a micrometre)
  const bool flat = std::fabs(ab[2]) <= 1e-9 * std::max(1.0, len) + 1e-6;
  c->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double s =
        flat ? static_cast<double>(i) / static_cast<double>(n - 1) : (r[i][2] - a[2]) / ab[2];
    for (int k = 0; k < 3; ++k) (*c)[i][k] = a[k] + s * ab[k];
  }
  // the ends exactly: no rounding moves the balloon or the sail
  c->front() = a;
  c->back() = b;
  return true;
}

}  // namespace

TetherBow ComputeTetherBow(const std::vector<Vec3>& nodes_P) {
  TetherBow bow;
  std::vector<Vec3> c;
  if (!ChordPoints(nodes_P, &c)) return bow;
  const size_t n = nodes_P.size();
  bow.east.resize(n);
  bow.north.resize(n);
  bow.altitude.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 d_P = {nodes_P[i][0] - c[i][0], nodes_P[i][1] - c[i][1], nodes_P[i][2] - c[i][2]};
    const Vec3 d_W = PaperToWorld(d_P);
    bow.east[i] = d_W[0];
    bow.north[i] = d_W[1];
    bow.altitude[i] = AltitudeFromPaperZ(nodes_P[i][2]);
    const double m = std::sqrt(d_P[0] * d_P[0] + d_P[1] * d_P[1] + d_P[2] * d_P[2]);
    if (m > bow.max_offset) {
      bow.max_offset = m;
      bow.max_node = static_cast<int>(i);
    }
  }
  double along = 0;
  for (size_t i = 1; i < n; ++i) {
    along += std::hypot(nodes_P[i][0] - nodes_P[i - 1][0], nodes_P[i][1] - nodes_P[i - 1][1],
                        nodes_P[i][2] - nodes_P[i - 1][2]);
  }
  const Vec3& a = nodes_P.front();
  const Vec3& b = nodes_P.back();
  bow.shortening = along - std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  return bow;
}

std::vector<Vec3> ExaggerateBow(const std::vector<Vec3>& nodes_P, double gain) {
  std::vector<Vec3> c;
  if (!ChordPoints(nodes_P, &c)) return nodes_P;
  std::vector<Vec3> out(nodes_P.size());
  for (size_t i = 0; i < nodes_P.size(); ++i) {
    for (int k = 0; k < 3; ++k) out[i][k] = c[i][k] + gain * (nodes_P[i][k] - c[i][k]);
  }
  return out;
}

}  // namespace stratosat
