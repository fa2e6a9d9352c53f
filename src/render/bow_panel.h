// The video's panel of a segmented tether's true-scale shape (frame_renderer.h): the east and north
// offsets of the nodes from the chord (tether_bow.h) against altitude, painted by the CPU into a
// frame that was read back.
//
// The plot rectangle's top is the balloon's altitude, its bottom the sail's, its centre line the
// chord (dashed grey) and its left and right edges -scale and +scale metres (BowPanelScale: a
// round figure at least the largest offset, so the scale changes in steps, not every frame); faint
// lines at +-scale / 2. East is drawn in kBowEastRgb, north in kBowNorthRgb.
#ifndef STRATOSAT_RENDER_BOW_PANEL_H_
#define STRATOSAT_RENDER_BOW_PANEL_H_

#include <mujoco/mujoco.h>

#include <vector>

#include "render/tether_bow.h"

namespace stratosat {

// the curves' colours [0..255]
inline constexpr unsigned char kBowEastRgb[3] = {90, 200, 255};   // light blue
inline constexpr unsigned char kBowNorthRgb[3] = {190, 255, 90};  // lime

// the least of 10, 20, 50, 100, 200, 500, 1000, ... m that is >= max_offset (10 m when it is not
// finite or above 1e7 m, which no tether of this project reaches)
double BowPanelScale(double max_offset);

// the plot's pixel of (offset [m] from the chord, altitude [m]) for bow, window coordinates
// (x from the left, y from the BOTTOM, as OpenGL's rectangles); not clipped to the plot
void BowPanelPixel(const mjrRect& plot, const TetherBow& bow, double scale, double offset,
                   double altitude, double* x, double* y);

// a line from (x0, y0) to (x1, y1) [pixels, window coordinates] in rgb, `thickness` pixels wide,
// clipped to clip and to the frame (rgba as for PaintBowPanel)
void PaintPanelLine(std::vector<unsigned char>& rgba, int width, int height, const mjrRect& clip,
                    double x0, double y0, double x1, double y1, int thickness,
                    const unsigned char rgb[3]);

// Paints the chord line, the grid lines and the two curves into rgba (width x height pixels,
// RGBA, rows from the BOTTOM: FrameRenderer::Finish's readback) inside plot, clipped to it and to
// the frame; lines `thickness` pixels wide. Nothing for a bow that is not valid().
void PaintBowPanel(std::vector<unsigned char>& rgba, int width, int height, const mjrRect& plot,
                   const TetherBow& bow, double scale, int thickness);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_BOW_PANEL_H_
