// The shape panel's painting (render/bow_panel.h): its scale steps, the curves where the mapping
// puts them, clipping, and frames it must leave alone.
#include "render/bow_panel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace stratosat {
namespace {

constexpr int kW = 200, kH = 160;

std::vector<unsigned char> Black() { return std::vector<unsigned char>(kW * kH * 4, 0); }

// pixel (x, y), window coordinates (y from the bottom)
const unsigned char* At(const std::vector<unsigned char>& rgba, int x, int y) {
  return rgba.data() + 4 * (static_cast<size_t>(y) * kW + x);
}

bool Is(const unsigned char* p, const unsigned char rgb[3]) {
  return p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2] && p[3] == 255;
}

// any pixel of colour rgb within r pixels of (x, y)?
bool Near(const std::vector<unsigned char>& rgba, double x, double y, int r,
          const unsigned char rgb[3]) {
  for (int yy = static_cast<int>(std::floor(y)) - r; yy <= static_cast<int>(std::floor(y)) + r;
       ++yy) {
    for (int xx = static_cast<int>(std::floor(x)) - r; xx <= static_cast<int>(std::floor(x)) + r;
         ++xx) {
      if (xx >= 0 && xx < kW && yy >= 0 && yy < kH && Is(At(rgba, xx, yy), rgb)) return true;
    }
  }
  return false;
}

TEST(BowPanel, ScaleIsTheNextRoundFigure) {
  EXPECT_EQ(BowPanelScale(0), 10);
  EXPECT_EQ(BowPanelScale(10), 10);
  EXPECT_EQ(BowPanelScale(10.01), 20);
  EXPECT_EQ(BowPanelScale(94.9), 100);
  EXPECT_EQ(BowPanelScale(150), 200);
  EXPECT_EQ(BowPanelScale(201), 500);
  EXPECT_EQ(BowPanelScale(999), 1000);
  EXPECT_EQ(BowPanelScale(std::numeric_limits<double>::quiet_NaN()), 10);
  EXPECT_EQ(BowPanelScale(std::numeric_limits<double>::infinity()), 10);
  EXPECT_EQ(BowPanelScale(1e8), 10);
}

TEST(BowPanel, CurvesAreWhereTheMappingPutsThem) {
  // a bow of 60 m east and 30 m south at mid-altitude
  const TetherBow bow = ComputeTetherBow({{0, 0, -35000}, {60, 30, -27500}, {0, 0, -20000}});
  ASSERT_TRUE(bow.valid());
  const mjrRect plot = {20, 30, 160, 110};
  std::vector<unsigned char> rgba = Black();
  PaintBowPanel(rgba, kW, kH, plot, bow, 100, 2);
  double x = 0, y = 0;
  // the mapping: +-100 m at the plot's edges, the balloon's altitude at its top
  BowPanelPixel(plot, bow, 100, 60, 27500, &x, &y);
  EXPECT_NEAR(x, 20 + 0.8 * 159, 1e-9);  // (60 / 100 + 1) / 2 of the width - 1
  EXPECT_NEAR(y, 30 + 0.5 * 109, 1e-9);
  // one pixel: the painted squares start at the floor of the point, 2 pixels wide
  EXPECT_TRUE(Near(rgba, x, y, 1, kBowEastRgb));
  BowPanelPixel(plot, bow, 100, -30, 27500, &x, &y);
  EXPECT_TRUE(Near(rgba, x, y, 1, kBowNorthRgb));
  // both curves start on the chord at the balloon: east is drawn over north there
  BowPanelPixel(plot, bow, 100, 0, 35000, &x, &y);
  EXPECT_TRUE(Near(rgba, x, y, 1, kBowEastRgb));
  // where the east curve is at mid-altitude, no north, and the other way round
  BowPanelPixel(plot, bow, 100, 60, 27500, &x, &y);
  EXPECT_FALSE(Near(rgba, x, y, 1, kBowNorthRgb));
  // nothing outside the plot
  for (int yy = 0; yy < kH; ++yy) {
    for (int xx = 0; xx < kW; ++xx) {
      const bool inside = xx >= plot.left && xx < plot.left + plot.width && yy >= plot.bottom &&
                          yy < plot.bottom + plot.height;
      if (!inside) {
        ASSERT_EQ(At(rgba, xx, yy)[3], 0) << xx << ", " << yy;
      }
    }
  }
}

TEST(BowPanel, OffsetsBeyondTheScaleAreClippedToThePlot) {
  const TetherBow bow = ComputeTetherBow({{0, 0, -35000}, {1e6, -1e6, -27500}, {0, 0, -20000}});
  const mjrRect plot = {20, 30, 160, 110};
  std::vector<unsigned char> rgba = Black();
  PaintBowPanel(rgba, kW, kH, plot, bow, 10, 3);
  for (int yy = 0; yy < kH; ++yy) {
    for (int xx = 0; xx < kW; ++xx) {
      const bool inside = xx >= plot.left && xx < plot.left + plot.width && yy >= plot.bottom &&
                          yy < plot.bottom + plot.height;
      if (!inside) {
        ASSERT_EQ(At(rgba, xx, yy)[3], 0) << xx << ", " << yy;
      }
    }
  }
  // a plot partly outside the frame: painted within the frame only (no write out of bounds)
  std::vector<unsigned char> small = Black();
  PaintBowPanel(small, kW, kH, {150, 120, 300, 300}, bow, 10, 3);
  PaintPanelLine(small, kW, kH, {-50, -50, 400, 400}, -1e300, -1e300, 1e300, 1e300, 5, kBowEastRgb);
  EXPECT_TRUE(Is(At(small, 100, 100), kBowEastRgb));  // the diagonal, clipped to the frame
}

TEST(BowPanel, LeavesTheFrameAloneWhenItCannotPaint) {
  const TetherBow bow = ComputeTetherBow({{0, 0, -35000}, {60, 30, -27500}, {0, 0, -20000}});
  const mjrRect plot = {20, 30, 160, 110};
  const std::vector<unsigned char> black = Black();
  std::vector<unsigned char> rgba = black;
  PaintBowPanel(rgba, kW, kH, plot, TetherBow(), 100, 2);  // no bow
  EXPECT_EQ(rgba, black);
  for (double scale : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    PaintBowPanel(rgba, kW, kH, plot, bow, scale, 2);
    EXPECT_EQ(rgba, black) << scale;
  }
  std::vector<unsigned char> wrong(10, 0);  // not width * height * 4 bytes
  PaintBowPanel(wrong, kW, kH, plot, bow, 100, 2);
  PaintPanelLine(wrong, kW, kH, plot, 0, 0, 100, 100, 2, kBowEastRgb);
  EXPECT_EQ(wrong, std::vector<unsigned char>(10, 0));
}

}  // namespace
}  // namespace stratosat
