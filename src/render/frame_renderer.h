// One video frame of the stratospheric satellite, rendered headless with MuJoCo's OpenGL renderer.
//
// The system spans four orders of magnitude (a 45 m balloon, a 15 km tether, a 6 m^2 sail with a
// 2 m^2 rudder), so a frame is a composite:
//   overview  the whole frame: a free camera ~28 km from the tether midpoint, from the south-west,
//             sky and hazy ground; enlarged, labelled markers for the balloon and the sail (extra
//             scene geoms), the tether as a line between them, the sail's heading, a dashed plumb
//             line from the balloon to its ground track, wind arrows at 35 and 20 km
//   balloon   top-right inset, true scale: the balloon and the top of the tether
//   sail      bottom-right inset, true scale, seen from above with the nose to the right: wing,
//             boom and rudder. The MJCF's rudder geom is fixed to the sail body, so it is shown
//             as a translucent ghost at delta = 0, and the deflected rudder is an extra box turned
//             about the hinge (site "rudder_hinge") by rudder_gain * Overlay::delta (the angle may
//             be exaggerated, the size is not; the inset says by how much)
//   map       bottom-left inset, top view, north up: the balloon's ground track (yellow), the
//             desired orbit (green: the ground line world y = -y_d, frames.h, drawn ahead of the
//             balloon and as its history), 500 m grid lines, balloon and sail ground points
//   text      top-left: t, y, y_d, y - y_d, delta, psi; optional title at the top
// A segmented tether (Overlay::tether_P with its nodes) changes the overview and adds a panel:
//   overview  the tether as a polyline through its nodes with the bow from the chord exaggerated by
//             FrameStyle::tether_bow_gain (tether_bow.h: the horizontal offset at each node's
//             altitude, times the gain; balloon and sail stay in place), labelled with the gain;
//             the chord itself (what the controller observes) dashed grey; MuJoCo's own segment
//             geoms show the true-scale shape, about a pixel wide
//   shape     right, between the close-ups: the true-scale offsets of the nodes from the chord,
//             east and north, against altitude (bow_panel.h), with the scale in metres; left out
//             when the frame is too small for it (640x360 has it, 480x270 not). With gl_text its axis
//             labels are not drawn
//   text      three more lines: the largest bow, the chord's shortening (tether length along the
//             nodes minus the chord) and the top tension
// Each view has its own clip planes (overview 10 m .. 200 km, close-ups 0.1 m .. 2 km). Speed: by
// default nothing is textured (Mesa's software rasterizer switches shader variants whenever
// texturing changes, which about doubles a frame's cost): the overview's sky is a haze-blue wall
// and the ground is plain with a 10 km grid, both faded by haze; FrameStyle::textures restores the
// model's skybox and checker ground. The close-ups have a black background. Every draw call and
// state change costs the software rasterizer, so the lines of a view are one OpenGL draw per colour
// after mjr_render (drawn as MuJoCo 2.2.2 draws an mjGEOM_LINE: 3 px, unlit, fogged, translucent
// ones twice), and the text overlays and labels are painted by the CPU after the readback
// (text_painter.h) unless FrameStyle::gl_text. The sky wall is drawn only up to 20 km (hiding the
// far ground, as the whole wall did); above that the wall's image, rendered once, is pasted where
// the overview drew nothing (the overview camera, the wall, its light and fog move together, so
// the image holds for every frame).
//
// Coordinates: MuJoCo world (x east, y north, z up). The paper's y (south) and y_d are converted
// with frames.h only. For float precision far from the origin (the balloon drifts ~250 km east in
// 10000 s) the renderer shifts its scratch copy of the state east-west by a multiple of the ground
// texture's period, so the picture is unchanged.
//
// The renderer owns a copy of the model (mj_copyModel): it raises the offscreen buffer to the frame
// size and changes visual settings (ground size, haze, anti-aliasing) without touching the
// simulation's model, and it computes the kinematics of the frame in its own mjData from the
// caller's qpos, so Render() takes the simulation's data const. One thread per renderer (its OpenGL
// context is current in the calling thread).
#ifndef STRATOSAT_RENDER_FRAME_RENDERER_H_
#define STRATOSAT_RENDER_FRAME_RENDERER_H_

#include <mujoco/mujoco.h>

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/frames.h"
#include "render/offscreen_context.h"
#include "render/tether_bow.h"
#include "render/text_painter.h"

namespace stratosat {

// what the text overlay shows, in the paper's coordinates (x east, y SOUTH, z down)
struct Overlay {
  double t = 0;                                           // simulated time [s]
  double y = 0;                                           // balloon y [m]
  double y_d = std::numeric_limits<double>::quiet_NaN();  // desired y [m]; NaN: none
  double delta = 0;                                       // rudder deflection [rad]
  double psi = 0;                                         // sail yaw [rad]
  // a segmented tether's nodes from the balloon to the sail, paper frame [m] (its N + 1 nodes,
  // ChainSim::NodePositions(); in the same state as the data drawn). Fewer than three: the rigid
  // rod, drawn straight from the balloon to the sail, and none of the segmented tether's decor
  std::vector<Vec3> tether_P;
  double top_tension = std::numeric_limits<double>::quiet_NaN();  // [N], with tether_P; NaN: "--"
};

struct FrameStyle {
  double rudder_gain = 5.0;          // drawn rudder angle / true delta [-] (1: true angle)
  double tether_bow_gain = 10.0;     // a segmented tether's drawn bow / true bow [-] (tether_bow.h)
  double overview_distance = 28000;  // overview camera distance from the tether midpoint [m]
  double overview_azimuth = 60;      // [deg], MuJoCo free camera (90: looking north)
  double overview_elevation = -12;   // [deg]
  double map_half_height = 2500;     // map inset: least half north-south extent shown [m]
  int multisamples = 0;              // anti-aliasing samples (4: smoother edges, ~2.5x the time)
  // the model's skybox and ground texture (prettier; ~2x the time in Mesa's software rasterizer,
  // which switches shader variants whenever texturing changes). false: a flat haze-blue sky
  // backdrop, a plain ground and a 10 km grid on it
  bool textures = false;
  // winds toward east at the balloon and at the sail [m/s], drawn as arrows; NaN: not drawn
  double wind_balloon = std::numeric_limits<double>::quiet_NaN();
  double wind_sail = std::numeric_limits<double>::quiet_NaN();
  std::string title;  // shown at the top of the frame (e.g. the scenario), may be empty
  // the text overlays and labels drawn by MuJoCo (mjr_overlay, geom labels) instead of painted by
  // the CPU after the readback (text_painter.h): the same overlay pixels at ~7 ms more per frame
  // (the labels then lie under the lines, which are drawn after mjr_render); for comparisons
  bool gl_text = false;
};

class FrameRenderer {
 public:
  // the parts of the composite frame
  enum View { kOverview = 0, kBalloon, kSail, kMap, kNumViews };

  // m: the simulation's model (copied; bodies "balloon" and "sail", geom "rudder", site
  // "rudder_hinge" required). width, height: frame size [pixels], even, >= 16. Creates its own
  // OSMesa context. Throws std::runtime_error.
  FrameRenderer(const mjModel* m, int width, int height, const FrameStyle& style = FrameStyle());
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // renders the state in d (qpos, qvel, ctrl, time are read) with overlay o into rgb_top_down
  // (width * height * 3 bytes, rows from the top); appends the balloon's ground point to the track
  void Render(const mjData* d, const Overlay& o, std::vector<unsigned char>& rgb_top_down);

  // Render() in two halves, for overlapping work with the rasterizer: Submit() draws the frame of
  // d and o (d is not read after it returns) and hands it to the rasterizer's worker threads;
  // Finish() waits for them and reads the frame into rgba_bottom_up (width * height * 4 bytes,
  // RGBA, rows from the BOTTOM: OpenGL's order and format, so no conversion). One Finish() after
  // each Submit(); std::logic_error otherwise.
  void Submit(const mjData* d, const Overlay& o);
  void Finish(std::vector<unsigned char>& rgba_bottom_up);

  // what Render() does to the ground track for a frame that is not drawn (d, o as for Render)
  void SkipFrame(const mjData* d, const Overlay& o);

  // forgets the ground track (a new run)
  void ResetTrack() { track_.clear(); }

  // pixel (column, row from the top) where the world point p_W appeared in view v in the last
  // Render(); false if it was behind that view's camera or outside its rectangle
  bool Project(View v, const double p_W[3], double* col, double* row) const;

  // the shape panel's plot rectangle (OpenGL window coordinates, bow_panel.h) and scale [m] in the
  // last Render(); false when it had no panel (a rigid tether, or the frame too small)
  bool BowPlot(mjrRect* plot, double* scale) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct TrackPoint {
    double x, y;  // balloon ground point, world [m]
    double y_d;   // desired orbit, world y [m]; NaN: none
  };

  void UpdateKinematics(const mjData* d);
  void AppendTrack(const Overlay& o);  // the balloon's ground point of d_
  void RenderView(View v, const Overlay& o);
  void AddOverviewDecor(const Overlay& o);
  void AddSkyAndGrid();
  void AddSkyWall(double top);  // the sky backdrop from the ground to top [m]
  void CaptureSky();            // sky_: the whole wall, once
  void PasteSky(std::vector<unsigned char>& rgba) const;  // sky_ where the overview drew nothing
  void AddSailDecor(const Overlay& o);
  void AddCurvedTether(const Overlay& o);  // the overview's segmented tether (header comment)
  void ThinTether();                       // the tether's geoms at true thickness (close-ups)
  void SubmitBowPanel();                   // the shape panel's background, title and labels
  int LineThickness() const;               // of the shape panel's curves [pixels]
  void PaintBowLegend(std::vector<unsigned char>& rgba) const;  // its colour swatches
  int TextWidth(const char* text) const;                        // of the normal font [pixels]
  void AddMapDecor(const Overlay& o);
  void AddTrack(double z, double x_min, double x_max, double ahead);
  void PlaceGround(View v, const double lookat[3]);
  void SetClip(double znear, double zfar);
  // mjr_overlay(mjFONT_NORMAL, ...) now (gl_text) or painted after the readback
  void PaintText(std::vector<unsigned char>& rgba);  // the pending text, after the readback
  void Text(int gridpos, const mjrRect& viewport, const std::string& text,
            const std::string& text2 = "");
  mjvGeom* NewGeom();
  void AddLine(const double a[3], const double b[3], const float rgba[4]);
  void DrawLines();          // this view's lines, after mjr_render
  void PlaceLabels(View v);  // this view's labels: where they are painted after the readback
  void AddSphere(const double p[3], double radius, const float rgba[4], const char* label);
  void AddArrow(const double a[3], const double b[3], double radius, const float rgba[4]);
  void AddLabel(const double p[3], const char* label);
  mjrRect Rect(View v) const { return rects_[v]; }
  double WorldX(double x_true) const { return x_true - shift_x_; }

  int width_, height_;
  FrameStyle style_;
  std::unique_ptr<OffscreenContext> gl_;
  mjModel* m_ = nullptr;  // the renderer's own copy
  mjData* d_ = nullptr;   // scratch kinematics of the frame (shifted east-west by shift_x_)
  mjvScene scn_;
  mjvOption opt_;
  mjrContext con_;
  mjvCamera cam_[kNumViews];
  mjvGLCamera glcam_[kNumViews];
  mjrRect rects_[kNumViews];
  bool rendered_[kNumViews] = {};
  double shift_x_ = 0;        // world x subtracted from the scratch state [m]
  double ground_period_ = 0;  // ground texture period along x and y [m]
  double scale_ = 1;          // height / 720
  double map_half_h_ = 0;     // north-south half extent of the map in the last frame [m]
  int body_balloon_ = -1, body_sail_ = -1, geom_rudder_ = -1, geom_ground_ = -1;
  std::vector<char> tether_geom_;  // per geom: the rigid "tether" or a chain's "seg{i}"
  TetherBow bow_;                  // of the frame submitted; not valid() for a rigid tether
  mjrRect panel_ = {0, 0, 0, 0};   // the shape panel with its frame (width 0: none fits)
  mjrRect plot_ = {0, 0, 0, 0};    // its plot rectangle
  double plot_scale_ = 0;          // [m] at the plot's edges (BowPanelScale)
  int legend_x_[2] = {0, 0};       // its legend's swatches, left ends [pixels]
  std::string title_;              // its title
  bool plotted_ = false;           // the last frame had the panel
  int site_hinge_ = -1, jnt_x_ = -1;
  std::vector<TrackPoint> track_;
  std::vector<unsigned char> readback_;  // OpenGL's bottom-up rows
  std::vector<unsigned char> scratch_;   // multisampled readback (RGB)
  bool submitted_ = false;               // Submit() without its Finish() yet
  bool sky_wanted_ = false, capturing_sky_ = false;
  std::vector<unsigned char> sky_;  // the overview's wall alone, RGBA rows from the bottom
  std::vector<std::vector<std::pair<int, int>>> sky_spans_;  // per row: [x0, x1) outside insets
  struct PendingText {
    int gridpos;
    mjrRect viewport;
    std::string text, text2;
  };
  std::unique_ptr<TextPainter> text_;  // null with gl_text
  struct Line {
    float a[3], b[3];   // ends, world (shifted) [m]
    const float* rgba;  // one of the colour constants: the lines of one colour are one draw
  };
  std::vector<Line> lines_;  // of the view being drawn
  std::vector<float> line_xyz_;
  struct Label {
    double p[3];  // world (shifted) [m]
    std::string text;
  };
  std::vector<Label> labels_;  // of the view being drawn
  struct PendingLabel {
    bool skip_insets;  // the overview's: not painted over the insets drawn after it
    int x, y;          // window pixel of the text's lower left corner
    std::string text;
  };
  std::vector<PendingLabel> pending_labels_;
  // the OpenGL entry points for the lines
  struct Gl {
    void (*enable)(unsigned) = nullptr;
    void (*disable)(unsigned) = nullptr;
    void (*line_width)(float) = nullptr;
    void (*bind_buffer)(unsigned, unsigned) = nullptr;
    void (*enable_client_state)(unsigned) = nullptr;
    void (*disable_client_state)(unsigned) = nullptr;
    void (*vertex_pointer)(int, unsigned, int, const void*) = nullptr;
    void (*color4fv)(const float*) = nullptr;
    void (*draw_arrays)(unsigned, int, int) = nullptr;
    void (*depth_mask)(unsigned char) = nullptr;
    void (*blend_func)(unsigned, unsigned) = nullptr;
  } glf_;
  std::vector<PendingText> pending_text_;
  void (*gl_flush_)() = nullptr;
  void (*gl_read_pixels_)(int, int, int, int, unsigned, unsigned, void*) = nullptr;
};

// RGBA rows from the bottom (FrameRenderer::Finish) -> RGB rows from the top; throws
// std::invalid_argument when the frame is not width * height * 4 bytes
void ToRgbTopDown(const std::vector<unsigned char>& rgba_bottom_up, int width, int height,
                  std::vector<unsigned char>& rgb_top_down);

}  // namespace stratosat

#endif  // STRATOSAT_RENDER_FRAME_RENDERER_H_
