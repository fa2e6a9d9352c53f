#include "render/bow_panel.h"

#include <algorithm>
#include <cmath>

namespace stratosat {

namespace {

constexpr unsigned char kChordRgb[3] = {150, 150, 150};
constexpr unsigned char kGridRgb[3] = {70, 70, 70};

}  // namespace

// squares of the line's thickness at half-pixel steps along it
void PaintPanelLine(std::vector<unsigned char>& rgba, int width, int height, const mjrRect& clip,
                    double x0, double y0, double x1, double y1, int thickness,
                    const unsigned char rgb[3]) {
  if (rgba.size() != static_cast<size_t>(width) * height * 4) return;
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const int xmin = std::max(0, clip.left), xmax = std::min(width, clip.left + clip.width);
  const int ymin = std::max(0, clip.bottom), ymax = std::min(height, clip.bottom + clip.height);
  if (xmin >= xmax || ymin >= ymax) return;
  // a segment far outside (a huge offset) is clipped to the plot first, so the steps stay few
  const double big = 4.0 * (width + height);
  x0 = std::clamp(x0, -big, big);
  x1 = std::clamp(x1, -big, big);
  y0 = std::clamp(y0, -big, big);
  y1 = std::clamp(y1, -big, big);
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = static_cast<int>(std::ceil(2.0 * len)) + 1;
  const int lo = (thickness - 1) / 2, hi = thickness / 2;
  for (int s = 0; s <= steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    const int cx = static_cast<int>(std::floor(x0 + f * (x1 - x0)));
    const int cy = static_cast<int>(std::floor(y0 + f * (y1 - y0)));
    for (int y = std::max(ymin, cy - lo); y <= std::min(ymax - 1, cy + hi); ++y) {
      unsigned char* row = rgba.data() + 4 * (static_cast<size_t>(width) * y);
      for (int x = std::max(xmin, cx - lo); x <= std::min(xmax - 1, cx + hi); ++x) {
        unsigned char* p = row + 4 * x;
        p[0] = rgb[0];
        p[1] = rgb[1];
        p[2] = rgb[2];
        p[3] = 255;
      }
    }
  }
}

double BowPanelScale(double max_offset) {
  if (!std::isfinite(max_offset) || max_offset > 1e7) return 10.0;
  for (double decade = 10.0; decade <= 1e7; decade *= 10.0) {
    for (double f : {1.0, 2.0, 5.0}) {
      if (f * decade >= max_offset) return f * decade;
    }
  }
  return 1e7;
}

void BowPanelPixel(const mjrRect& plot, const TetherBow& bow, double scale, double offset,
                   double altitude, double* x, double* y) {
  *x = plot.left + 0.5 * (offset / scale + 1.0) * (plot.width - 1);
  const double top = bow.altitude.empty() ? 0.0 : bow.altitude.front();
  const double bottom = bow.altitude.empty() ? 0.0 : bow.altitude.back();
  const double f = std::fabs(top - bottom) > 1e-6 ? (altitude - bottom) / (top - bottom) : 0.5;
  *y = plot.bottom + f * (plot.height - 1);
}

void PaintBowPanel(std::vector<unsigned char>& rgba, int width, int height, const mjrRect& plot,
                   const TetherBow& bow, double scale, int thickness) {
  if (!bow.valid() || rgba.size() != static_cast<size_t>(width) * height * 4) return;
  if (!(scale > 0) || !std::isfinite(scale)) return;
  thickness = std::max(1, thickness);
  const double top = bow.altitude.front(), bottom = bow.altitude.back();
  double xa = 0, ya = 0, xb = 0, yb = 0;
  // faint grid at +-scale / 2, then the chord, dashed (12 dashes)
  for (double g : {-0.5 * scale, 0.5 * scale}) {
    BowPanelPixel(plot, bow, scale, g, top, &xa, &ya);
    BowPanelPixel(plot, bow, scale, g, bottom, &xb, &yb);
    PaintPanelLine(rgba, width, height, plot, xa, ya, xb, yb, 1, kGridRgb);
  }
  constexpr int kDashes = 12;
  for (int i = 0; i < kDashes; ++i) {
    const double h0 = top + (bottom - top) * i / kDashes;
    const double h1 = top + (bottom - top) * (i + 0.5) / kDashes;
    BowPanelPixel(plot, bow, scale, 0.0, h0, &xa, &ya);
    BowPanelPixel(plot, bow, scale, 0.0, h1, &xb, &yb);
    PaintPanelLine(rgba, width, height, plot, xa, ya, xb, yb, 1, kChordRgb);
  }
  const std::vector<double>* curves[2] = {&bow.north, &bow.east};  // east on top
  const unsigned char* colours[2] = {kBowNorthRgb, kBowEastRgb};
  for (int c = 0; c < 2; ++c) {
    const std::vector<double>& v = *curves[c];
    for (size_t i = 1; i < v.size(); ++i) {
      BowPanelPixel(plot, bow, scale, v[i - 1], bow.altitude[i - 1], &xa, &ya);
      BowPanelPixel(plot, bow, scale, v[i], bow.altitude[i], &xb, &yb);
      PaintPanelLine(rgba, width, height, plot, xa, ya, xb, yb, thickness, colours[c]);
    }
  }
}

}  // namespace stratosat
