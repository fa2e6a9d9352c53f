#include "render/frame_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "model/frames.h"
#include "mujoco/chain_mjcf.h"
#include "mujoco/mjcf_builder.h"
#include "render/bow_panel.h"

namespace stratosat {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// colours [rgba]
constexpr float kBalloonRgba[4] = {1.0f, 0.82f, 0.2f, 1.0f};
constexpr float kSailRgba[4] = {1.0f, 0.4f, 0.1f, 1.0f};
constexpr float kTetherRgba[4] = {0.95f, 0.95f, 0.95f, 1.0f};
constexpr float kChordRgba[4] = {0.6f, 0.6f, 0.6f, 1.0f};  // a segmented tether's chord, dashed
constexpr float kPlumbRgba[4] = {0.8f, 0.8f, 0.8f, 0.5f};
constexpr float kTrackRgba[4] = {1.0f, 0.92f, 0.2f, 1.0f};
constexpr float kOrbitRgba[4] = {0.2f, 1.0f, 0.45f, 1.0f};
constexpr float kGridRgba[4] = {0.75f, 0.78f, 0.72f, 0.35f};
constexpr float kRudderRgba[4] = {0.9f, 0.08f, 0.08f, 1.0f};
constexpr float kGhostRgba[4] = {0.85f, 0.85f, 0.9f, 0.55f};  // the MJCF rudder, fixed at delta = 0
constexpr float kWindRgba[4] = {0.55f, 0.85f, 1.0f, 1.0f};
constexpr float kInvisible[4] = {0, 0, 0, 0};
constexpr float kGroundRgba[4] = {0.28f, 0.335f, 0.24f, 1.0f};    // plain ground
constexpr float kGroundGridRgba[4] = {0.4f, 0.46f, 0.36f, 1.0f};  // its 10 km grid
constexpr float kHazeRgba[4] = {0.33f, 0.45f, 0.66f, 1.0f};       // fog and sky backdrop

// lengths of the decor, as fractions of the view's camera distance [-]
constexpr double kBalloonMarker = 0.011;  // overview balloon marker radius
constexpr double kSailMarker = 0.008;     // overview sail marker radius
constexpr double kHeadingArrow = 0.12;    // overview sail heading arrow length
constexpr double kWindPerMps = 0.006;     // overview wind arrow length per m/s of wind [1/(m/s)]
constexpr double kWindRadius = 0.0025;    // overview wind arrow shaft radius
constexpr double kMapMarker = 0.018;      // map markers radius

// clip planes of the views [m]: overview sees 200 km of ground, the close-ups 2 km
constexpr double kOverviewNear = 10, kOverviewFar = 200e3;
constexpr double kCloseNear = 0.1, kCloseFar = 2000;

// in the true-scale insets the tether is drawn with this radius instead of the MJCF's exaggerated
// display radius [m]
constexpr double kSailViewTetherRadius = 0.03;
// mjr_overlay's padding (render_gl2.c, draw_overlay's PAD; text_painter.cc) [pixels]
constexpr int kOverlayPad = 5;
// map inset and overview ground grid spacing [m]
constexpr double kMapGrid = 500, kGroundGrid = 10e3;
// the overview's sky backdrop: a wall this far beyond the lookat point, inside the far clip [m]
constexpr double kBackdropDistance = 150e3;
// ... drawn from the ground up to this height [m]; above it the sky is the wall's image, captured
// once (CaptureSky), pasted where nothing else was drawn. Its top must stay above the far ground
// (up to the far clip plane, 200 km, seen ~9 deg below the horizontal) that the wall hides: at
// 20 km it is seen ~4 deg below the horizontal from the overview camera (~33 km up, ~178 km away)
constexpr double kSkyBandTop = 20e3;
// ground track: most segments drawn per view [-]
constexpr int kTrackMaxSegments = 80;

int FontScaleFor(int height) {
  // 150 % at 720 rows, in MuJoCo's steps of 50 %
  const int s = static_cast<int>(std::lround(150.0 * height / 720.0 / 50.0)) * 50;
  return std::clamp(s, 50, 300);
}

int RequireId(const mjModel* m, int type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error(std::string("FrameRenderer: the model has no ") + what + " \"" + name +
                             "\"");
  }
  return id;
}

// orthonormal frame (row-major, as mjvGeom::mat) whose z axis is the unit vector z
void FrameFromZ(const double z[3], float mat[9]) {
  mjtNum quat[4], m9[9];
  mju_quatZ2Vec(quat, z);
  mju_quat2Mat(m9, quat);
  for (int i = 0; i < 9; ++i) mat[i] = static_cast<float>(m9[i]);
}

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, int width, int height, const FrameStyle& style)
    : width_(width), height_(height), style_(style), scale_(height / 720.0) {
  if (width < 16 || height < 16 || width % 2 || height % 2) {
    throw std::runtime_error("FrameRenderer: frame size must be even and at least 16x16, got " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  gl_ = std::make_unique<OffscreenContext>();
  // our own copy of the model: only its visual settings change
  m_ = mj_copyModel(nullptr, m);
  if (!m_) throw std::runtime_error("FrameRenderer: could not copy the model");
  m_->vis.global.offwidth = std::max(m_->vis.global.offwidth, width);
  m_->vis.global.offheight = std::max(m_->vis.global.offheight, height);
  m_->vis.quality.shadowsize = 0;
  m_->vis.quality.offsamples = std::max(0, style.multisamples);
  d_ = mj_makeData(m_);
  try {
    body_balloon_ = RequireId(m_, mjOBJ_BODY, mjcf_names::kBalloon, "body");
    body_sail_ = RequireId(m_, mjOBJ_BODY, mjcf_names::kSail, "body");
    geom_rudder_ = RequireId(m_, mjOBJ_GEOM, "rudder", "geom");
    site_hinge_ = RequireId(m_, mjOBJ_SITE, "rudder_hinge", "site");
    jnt_x_ = RequireId(m_, mjOBJ_JOINT, mjcf_names::kBalloonX, "joint");
    if (m_->jnt_type[jnt_x_] != mjJNT_SLIDE || std::fabs(m_->jnt_axis[3 * jnt_x_] - 1.0) > 1e-12) {
      throw std::runtime_error("FrameRenderer: joint balloon_x must slide along the world x axis");
    }
  } catch (...) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
  // the tether's geoms (optional): the rigid rod, or a chain's segments
  tether_geom_.assign(static_cast<size_t>(m_->ngeom), 0);
  const int geom_tether = mj_name2id(m_, mjOBJ_GEOM, mjcf_names::kTether);
  if (geom_tether >= 0) tether_geom_[static_cast<size_t>(geom_tether)] = 1;
  for (int i = 0; i < m_->ngeom; ++i) {
    const int g = mj_name2id(m_, mjOBJ_GEOM, ChainSegmentName(i).c_str());
    if (g < 0) break;
    tether_geom_[static_cast<size_t>(g)] = 1;
  }
  geom_ground_ = mj_name2id(m_, mjOBJ_GEOM, "ground");  // optional
  if (geom_ground_ >= 0 && m_->geom_type[geom_ground_] == mjGEOM_PLANE) {
    // the texture repeats every 2 size / texrepeat along x (MuJoCo's 2D plane mapping); moving the
    // plane by whole periods keeps its pattern fixed on the ground
    const int mat = m_->geom_matid[geom_ground_];
    const double size_x = m_->geom_size[3 * geom_ground_];
    if (mat >= 0 && m_->mat_texrepeat[2 * mat] > 0 && !m_->mat_texuniform[mat]) {
      ground_period_ = 2.0 * size_x / m_->mat_texrepeat[2 * mat];
    }
    // reach the overview's far clip plane (the texture keeps its period), and a coarse
    // tessellation: the plane is lit by directional lights only, a fine grid costs time
    const double grow = std::max(1.0, kOverviewFar / size_x);
    m_->geom_size[3 * geom_ground_] *= grow;
    m_->geom_size[3 * geom_ground_ + 1] *= grow;
    if (mat >= 0) {
      m_->mat_texrepeat[2 * mat] *= grow;
      m_->mat_texrepeat[2 * mat + 1] *= grow;
    }
    m_->geom_size[3 * geom_ground_ + 2] = m_->geom_size[3 * geom_ground_] / 8;
    if (!style.textures) {
      // a plain ground of the checker's mean colour (the overview draws a grid on it)
      m_->geom_matid[geom_ground_] = -1;
      std::memcpy(m_->geom_rgba + 4 * geom_ground_, kGroundRgba, sizeof kGroundRgba);
    }
    // haze over the distant ground, the colour of the sky's lower part
    m_->vis.map.fogstart = static_cast<float>(60e3 / m_->stat.extent);
    m_->vis.map.fogend = static_cast<float>(kOverviewFar / m_->stat.extent);
    std::memcpy(m_->vis.rgba.fog, kHazeRgba, sizeof kHazeRgba);
  } else {
    geom_ground_ = -1;
  }

  mjv_defaultScene(&scn_);
  mjv_makeScene(m_, &scn_, 2000);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjr_makeContext(m_, &con_, FontScaleFor(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  gl_flush_ = gl_->Function<void (*)()>("glFlush");
  gl_read_pixels_ =
      gl_->Function<void (*)(int, int, int, int, unsigned, unsigned, void*)>("glReadPixels");
  glf_.enable = gl_->Function<void (*)(unsigned)>("glEnable");
  glf_.disable = gl_->Function<void (*)(unsigned)>("glDisable");
  glf_.line_width = gl_->Function<void (*)(float)>("glLineWidth");
  glf_.bind_buffer = gl_->Function<void (*)(unsigned, unsigned)>("glBindBuffer");
  glf_.enable_client_state = gl_->Function<void (*)(unsigned)>("glEnableClientState");
  glf_.disable_client_state = gl_->Function<void (*)(unsigned)>("glDisableClientState");
  glf_.vertex_pointer = gl_->Function<void (*)(int, unsigned, int, const void*)>("glVertexPointer");
  glf_.color4fv = gl_->Function<void (*)(const float*)>("glColor4fv");
  glf_.draw_arrays = gl_->Function<void (*)(unsigned, int, int)>("glDrawArrays");
  glf_.depth_mask = gl_->Function<void (*)(unsigned char)>("glDepthMask");
  glf_.blend_func = gl_->Function<void (*)(unsigned, unsigned)>("glBlendFunc");
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw std::runtime_error("FrameRenderer: offscreen rendering is not supported by this context");
  }
  scn_.flags[mjRND_SHADOW] = 0;
  scn_.flags[mjRND_REFLECTION] = 0;
  // the wall's image is pasted where the overview drew nothing: not with textures (no wall) nor
  // multisampled (edges would be partly the clear); nor with gl_text, the comparison style
  sky_wanted_ = !style.textures && con_.offSamples == 0 && !style.gl_text;
  if (!style.gl_text) {
    try {
      text_ = std::make_unique<TextPainter>(con_);
    } catch (...) {
      mjr_freeContext(&con_);
      mjv_freeScene(&scn_);
      mj_deleteData(d_);
      mj_deleteModel(m_);
      throw;
    }
  }

  // layout (OpenGL rectangles: origin at the bottom left); insets 30 % of the frame
  const int iw = static_cast<int>(0.30 * width) & ~1, ih = static_cast<int>(0.30 * height) & ~1;
  const int margin = std::max(2, static_cast<int>(std::lround(10 * scale_)));
  rects_[kOverview] = {0, 0, width, height};
  rects_[kBalloon] = {width - iw - margin, height - ih - margin, iw, ih};
  rects_[kSail] = {width - iw - margin, margin, iw, ih};
  rects_[kMap] = {margin, margin, iw, ih};
  for (mjvCamera& c : cam_) mjv_defaultCamera(&c);

  // the shape panel of a segmented tether: right, between the two close-ups, as wide as they are.
  // Inside: a title line (draw_overlay's box: PAD + a row of text, PAD from the top), the plot with
  // the altitudes at its left corners and the legend at its top right, and a row for the scale
  const int border = std::max(1, static_cast<int>(std::lround(2 * scale_)));
  const int ch = con_.charHeight;
  const mjrRect& up = rects_[kBalloon];
  const mjrRect& down = rects_[kSail];
  const int bottom = down.bottom + down.height + 2 * border + margin;
  const mjrRect panel = {down.left, bottom, down.width, up.bottom - 2 * border - margin - bottom};
  const int title_rows = 3 * kOverlayPad + 1 + ch;
  const int label_rows = 2 * kOverlayPad + ch;
  const mjrRect plot = {panel.left + kOverlayPad, panel.bottom + label_rows,
                        panel.width - 2 * kOverlayPad, panel.height - title_rows - label_rows};
  // the legend: a swatch, "east", a swatch, "north"; the widest labels: "35.0 km", "-1000" ...
  const int swatch = ch;
  const int legend =
      2 * (swatch + kOverlayPad) + TextWidth("east") + kOverlayPad + TextWidth("north");
  const int need = std::max(TextWidth("35.0 km") + 2 * kOverlayPad + legend,
                            TextWidth("-1000") + TextWidth("+1000 m") + 2 * ch);
  if (plot.height >= 3 * ch && plot.width >= need) {
    panel_ = panel;
    plot_ = plot;
    legend_x_[0] = plot.left + plot.width - legend;
    legend_x_[1] = legend_x_[0] + swatch + kOverlayPad + TextWidth("east") + kOverlayPad;
    title_ = "tether offset from the chord, true scale";
    if (TextWidth(title_.c_str()) + 2 * kOverlayPad + 8 > panel.width) {
      title_ = "tether shape, true scale";
    }
  }
}

int FrameRenderer::TextWidth(const char* text) const {
  int w = 0;
  for (const char* c = text; *c; ++c) {
    const unsigned char u = static_cast<unsigned char>(*c);
    if (u >= 32 && u < 127) w += con_.charWidth[u];
  }
  return w;
}

FrameRenderer::~FrameRenderer() {
  gl_->MakeCurrent();
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void FrameRenderer::UpdateKinematics(const mjData* d) {
  const int adr = m_->jnt_qposadr[jnt_x_];
  const double x = d->qpos[adr];
  shift_x_ = ground_period_ > 0 ? ground_period_ * std::floor(x / ground_period_) : x;
  d_->time = d->time;
  std::memcpy(d_->qpos, d->qpos, sizeof(mjtNum) * m_->nq);
  std::memcpy(d_->qvel, d->qvel, sizeof(mjtNum) * m_->nv);
  if (m_->nu) std::memcpy(d_->ctrl, d->ctrl, sizeof(mjtNum) * m_->nu);
  if (m_->na) std::memcpy(d_->act, d->act, sizeof(mjtNum) * m_->na);
  d_->qpos[adr] -= shift_x_;
  mj_kinematics(m_, d_);
  mj_camlight(m_, d_);
}

void FrameRenderer::Render(const mjData* d, const Overlay& o, std::vector<unsigned char>& rgb) {
  Submit(d, o);
  Finish(readback_);
  ToRgbTopDown(readback_, width_, height_, rgb);
}

void FrameRenderer::Submit(const mjData* d, const Overlay& o) {
  gl_->MakeCurrent();
  if (submitted_) throw std::logic_error("FrameRenderer: Submit twice without Finish");
  UpdateKinematics(d);
  AppendTrack(o);
  bow_ = o.tether_P.size() >= 3 ? ComputeTetherBow(o.tether_P) : TetherBow();

  // main view, then the insets with a thin frame around each: four strips (the inset's own clear
  // covers the inside, so one filled rectangle would give the same pixels at ~20 times the fill)
  if (sky_.empty() && sky_wanted_) CaptureSky();
  RenderView(kOverview, o);
  const int border = std::max(1, static_cast<int>(std::lround(2 * scale_)));
  for (View v : {kBalloon, kSail, kMap}) {
    const mjrRect r = rects_[v];
    const int w = r.width + 2 * border, l = r.left - border, b = r.bottom - border;
    for (const mjrRect& strip :
         {mjrRect{l, b, w, border}, mjrRect{l, r.bottom + r.height, w, border},
          mjrRect{l, r.bottom, border, r.height},
          mjrRect{r.left + r.width, r.bottom, border, r.height}}) {
      mjr_rectangle(strip, 0.85f, 0.85f, 0.85f, 1.0f);
    }
    RenderView(v, o);
  }

  if (bow_.valid()) SubmitBowPanel();
  plotted_ = bow_.valid() && panel_.width > 0;

  // text overlay
  char values[512];
  const double e = o.y - o.y_d;
  auto num = [](double v, const char* fmt) {
    char b[64];
    if (std::isnan(v)) return std::string("--");
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  std::snprintf(values, sizeof values, "%s s\n%s m\n%s m\n%s m\n%s deg\n%s deg",
                num(o.t, "%.0f").c_str(), num(o.y, "%.1f").c_str(), num(o.y_d, "%.1f").c_str(),
                num(e, "%+.2f").c_str(), num(o.delta * kRadToDeg, "%+.3f").c_str(),
                num(o.psi * kRadToDeg, "%+.2f").c_str());
  std::string names =
      "time t\nballoon y (south)\ndesired y_d\nerror y - y_d\nrudder delta\nsail yaw psi";
  if (bow_.valid()) {
    names += "\ntether bow (max)\nchord shortening\ntop tension";
    char more[256];
    std::snprintf(more, sizeof more, "\n%s m\n%s m\n%s N", num(bow_.max_offset, "%.1f").c_str(),
                  num(bow_.shortening, "%.2f").c_str(), num(o.top_tension, "%.0f").c_str());
    std::strncat(values, more, sizeof values - std::strlen(values) - 1);
  }
  Text(mjGRID_TOPLEFT, rects_[kOverview], names, values);

  if (!style_.title.empty()) {
    Text(mjGRID_TOPRIGHT, {0, 0, rects_[kBalloon].left - border - 4, height_}, style_.title);
  }

  // hands the frame to the rasterizer's threads; Finish() waits for them
  gl_flush_();
  submitted_ = true;
}

void FrameRenderer::SkipFrame(const mjData* d, const Overlay& o) {
  UpdateKinematics(d);
  AppendTrack(o);
}

void FrameRenderer::AppendTrack(const Overlay& o) {
  // ground track: the balloon's ground point (true world x), and the desired orbit there
  const mjtNum* pb = d_->xpos + 3 * body_balloon_;
  const double yd_W = std::isnan(o.y_d) ? std::nan("") : PaperToWorld({0.0, o.y_d, 0.0})[1];
  const TrackPoint tp{pb[0] + shift_x_, pb[1], yd_W};
  if (track_.empty() || std::hypot(tp.x - track_.back().x, tp.y - track_.back().y) > 1.0 ||
      (std::isnan(tp.y_d) != std::isnan(track_.back().y_d))) {
    track_.push_back(tp);
  } else {
    track_.back() = tp;
  }
}

void FrameRenderer::Finish(std::vector<unsigned char>& rgba) {
  gl_->MakeCurrent();
  if (!submitted_) throw std::logic_error("FrameRenderer: Finish without Submit");
  submitted_ = false;
  const size_t w = static_cast<size_t>(width_);
  rgba.resize(w * height_ * 4);
  if (con_.offSamples) {
    // multisampled: MuJoCo resolves into its second buffer and reads RGB from there
    std::vector<unsigned char>& rgb = scratch_;
    rgb.resize(w * height_ * 3);
    mjr_readPixels(rgb.data(), nullptr, rects_[kOverview], &con_);
    for (size_t i = 0; i < w * height_; ++i) {
      for (int c = 0; c < 3; ++c) rgba[4 * i + c] = rgb[3 * i + c];
      rgba[4 * i + 3] = 255;
    }
    if (plotted_) {
      PaintBowPanel(rgba, width_, height_, plot_, bow_, plot_scale_, LineThickness());
      if (text_) PaintBowLegend(rgba);
    }
    PaintText(rgba);
    return;
  }
  // RGBA bytes are the offscreen buffer's own format (GL_RGBA8): read without conversion, in
  // OpenGL's row order (bottom up); the offscreen buffer is bound for reading (mjr_setBuffer)
  gl_read_pixels_(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (!sky_.empty()) PasteSky(rgba);
  if (plotted_) {
    PaintBowPanel(rgba, width_, height_, plot_, bow_, plot_scale_, LineThickness());
    if (text_) PaintBowLegend(rgba);
  }
  PaintText(rgba);
}

void FrameRenderer::PaintText(std::vector<unsigned char>& rgba) {
  // labels: the overview's under the insets drawn after it (with their frames), the map's (the
  // last inset) anywhere
  const int border = std::max(1, static_cast<int>(std::lround(2 * scale_)));
  mjrRect insets[3];
  for (int i = 0; i < 3; ++i) {
    const mjrRect& r = rects_[kBalloon + i];
    insets[i] = {r.left - border, r.bottom - border, r.width + 2 * border, r.height + 2 * border};
  }
  for (const PendingLabel& l : pending_labels_) {
    text_->PaintLabel(rgba, width_, height_, l.x, l.y, l.text, l.skip_insets ? insets : nullptr,
                      l.skip_insets ? 3 : 0);
  }
  pending_labels_.clear();
  // the overlays in the order they were drawn; none of them overlaps what was drawn after it
  for (const PendingText& t : pending_text_) {
    text_->Paint(rgba, width_, height_, t.gridpos, t.viewport, t.text, t.text2);
  }
  pending_text_.clear();
}

void FrameRenderer::Text(int gridpos, const mjrRect& viewport, const std::string& text,
                         const std::string& text2) {
  if (text_) {
    pending_text_.push_back({gridpos, viewport, text, text2});
  } else {
    mjr_overlay(mjFONT_NORMAL, gridpos, viewport, text.c_str(), text2.c_str(), &con_);
  }
}

void FrameRenderer::RenderView(View v, const Overlay& o) {
  const mjtNum* pb = d_->xpos + 3 * body_balloon_;
  const mjtNum* ps = d_->xpos + 3 * body_sail_;
  mjvCamera& cam = cam_[v];
  cam.type = mjCAMERA_FREE;
  double znear = kCloseNear, zfar = kCloseFar;
  char title[200] = "";
  switch (v) {
    case kOverview:
      for (int i = 0; i < 3; ++i) cam.lookat[i] = 0.5 * (pb[i] + ps[i]);
      cam.distance = style_.overview_distance;
      cam.azimuth = style_.overview_azimuth;
      cam.elevation = style_.overview_elevation;
      znear = kOverviewNear;
      zfar = kOverviewFar;
      break;
    case kBalloon: {
      const int g = m_->body_geomadr[body_balloon_];
      const double r = m_->body_geomnum[body_balloon_] > 0 ? m_->geom_rbound[g] : 50.0;
      for (int i = 0; i < 3; ++i) cam.lookat[i] = pb[i];
      cam.lookat[2] -= 0.6 * r;
      cam.distance = 5.0 * r;
      cam.azimuth = style_.overview_azimuth;
      cam.elevation = -8;
      std::snprintf(title, sizeof title, "balloon, true scale (radius %.0f m)", r);
      break;
    }
    case kSail: {
      // centre between the sail's origin O_S and the rudder's trailing edge; nose to the right
      const mjtNum* R = d_->xmat + 9 * body_sail_;
      const mjtNum* gr = d_->geom_xpos + 3 * geom_rudder_;
      for (int i = 0; i < 3; ++i) cam.lookat[i] = 0.5 * (ps[i] + gr[i]);
      const double heading = std::atan2(R[3], R[0]);  // x_S in world, from east toward north
      cam.distance = 5.8;
      cam.azimuth = heading * kRadToDeg + 90.0;
      cam.elevation = -60;
      std::snprintf(title, sizeof title, "sail + rudder, true scale\nrudder angle drawn %gx",
                    style_.rudder_gain);
      break;
    }
    case kMap: {
      const double yd_W = std::isnan(o.y_d) ? pb[1] : PaperToWorld({0.0, o.y_d, 0.0})[1];
      // zoomed out as far as needed to show both the balloon and the orbit, which are kept in the
      // lower three quarters (the title covers the top)
      map_half_h_ = std::max(style_.map_half_height, std::fabs(pb[1] - yd_W) + 500.0);
      cam.lookat[0] = pb[0];
      cam.lookat[1] = 0.5 * (pb[1] + yd_W) + 0.2 * map_half_h_;
      cam.lookat[2] = 0;
      cam.distance = map_half_h_ / std::tan(0.5 * m_->vis.global.fovy / kRadToDeg);
      cam.azimuth = 90;  // north up, east right
      cam.elevation = -90;
      znear = kOverviewNear;
      zfar = 3 * cam.distance;
      std::snprintf(title, sizeof title,
                    "top view, north up, grid %.0f m\nyellow: ground track, green: orbit y_d",
                    kMapGrid);
      break;
    }
    default:
      return;
  }
  mjv_updateScene(m_, d_, &opt_, nullptr, &cam, mjCAT_ALL, &scn_);
  PlaceGround(v, cam.lookat);
  if (capturing_sky_) {
    scn_.ngeom = 0;
    AddSkyWall(kBackdropDistance);
  }
  switch (capturing_sky_ ? kNumViews : v) {  // no decor while capturing the sky
    case kOverview:
      AddOverviewDecor(o);
      break;
    case kBalloon:
      ThinTether();
      break;
    case kSail:
      AddSailDecor(o);
      break;
    case kMap:
      AddMapDecor(o);
      break;
    default:
      break;
  }
  SetClip(znear, zfar);
  // the skybox is a full-screen textured pass: the overview only, and only with textures
  scn_.flags[mjRND_SKYBOX] = v == kOverview && style_.textures;
  scn_.flags[mjRND_FOG] = v == kOverview && geom_ground_ >= 0;
  glcam_[v] = mjv_averageCamera(scn_.camera, scn_.camera + 1);
  mjr_render(rects_[v], &scn_, &con_);
  DrawLines();
  PlaceLabels(v);
  rendered_[v] = true;
  if (title[0]) Text(v == kSail ? mjGRID_BOTTOMLEFT : mjGRID_TOPLEFT, rects_[v], title);
}

void FrameRenderer::AddOverviewDecor(const Overlay& o) {
  const mjtNum* pb = d_->xpos + 3 * body_balloon_;
  const mjtNum* ps = d_->xpos + 3 * body_sail_;
  const double D = cam_[kOverview].distance;
  if (!style_.textures) AddSkyAndGrid();
  if (bow_.valid()) {
    AddCurvedTether(o);
  } else {
    AddLine(pb, ps, kTetherRgba);
  }
  // dashed plumb line from the balloon to its ground point
  constexpr int kDashes = 25;
  for (int i = 0; i < kDashes; ++i) {
    const double f0 = (i + 0.0) / kDashes, f1 = (i + 0.5) / kDashes;
    const double a[3] = {pb[0], pb[1], pb[2] * (1 - f0)}, b[3] = {pb[0], pb[1], pb[2] * (1 - f1)};
    AddLine(a, b, kPlumbRgba);
  }
  AddSphere(pb, kBalloonMarker * D, kBalloonRgba, "  balloon");
  AddSphere(ps, kSailMarker * D, kSailRgba, "  sail");
  // the sail's heading x_S
  const mjtNum* R = d_->xmat + 9 * body_sail_;
  const double L = kHeadingArrow * D;
  const double tip[3] = {ps[0] + L * R[0], ps[1] + L * R[3], ps[2] + L * R[6]};
  AddLine(ps, tip, kSailRgba);
  // winds (toward east), right of the system as seen by the camera
  const double az = cam_[kOverview].azimuth / kRadToDeg;
  const double right[2] = {std::sin(az), -std::cos(az)};  // camera's right, horizontal
  const double winds[2] = {style_.wind_balloon, style_.wind_sail};
  const mjtNum* at[2] = {pb, ps};
  for (int k = 0; k < 2; ++k) {
    if (!std::isfinite(winds[k]) || winds[k] <= 0) continue;
    const double len = kWindPerMps * D * winds[k];
    const double off = 0.06 * D;
    const double a[3] = {at[k][0] + off * right[0], at[k][1] + off * right[1], at[k][2]};
    const double b[3] = {a[0] + len, a[1], a[2]};
    AddArrow(a, b, kWindRadius * D, kWindRgba);
    char label[64];
    std::snprintf(label, sizeof label, "wind %.0f m/s", winds[k]);
    const double lp[3] = {a[0], a[1], a[2] + 0.025 * D};
    AddLabel(lp, label);
  }
  // the ground the overview can show: within its far clip plane
  const double x_true = cam_[kOverview].lookat[0] + shift_x_;
  AddTrack(5.0, x_true - kOverviewFar, x_true + kOverviewFar, 60e3);
}

void FrameRenderer::AddSkyAndGrid() {
  AddSkyWall(sky_.empty() ? kBackdropDistance : kSkyBandTop);
  const mjvCamera& cam = cam_[kOverview];
  // a ground grid fixed on the ground (multiples of kGroundGrid in true world coordinates)
  const double half = 100e3;
  const double x0 = cam.lookat[0] + shift_x_, y0 = cam.lookat[1];
  const double gx0 = kGroundGrid * std::floor((x0 - half) / kGroundGrid);
  const double gy0 = kGroundGrid * std::floor((y0 - half) / kGroundGrid);
  for (double gx = gx0; gx <= x0 + half; gx += kGroundGrid) {
    const double a[3] = {WorldX(gx), y0 - half, 2.0}, b[3] = {WorldX(gx), y0 + half, 2.0};
    AddLine(a, b, kGroundGridRgba);
  }
  for (double gy = gy0; gy <= y0 + half; gy += kGroundGrid) {
    const double a[3] = {WorldX(x0 - half), gy, 2.0}, b[3] = {WorldX(x0 + half), gy, 2.0};
    AddLine(a, b, kGroundGridRgba);
  }
}

void FrameRenderer::AddSkyWall(double top) {
  // sky: a vertical wall facing the camera beyond the lookat point, lit by the headlight and fogged
  // to the haze colour (untextured: far cheaper than the skybox in a software rasterizer); from
  // the ground up only: below the horizon the ground hides it, and its hidden part cost as much
  // rasterizer time (depth tests) as its visible part
  const mjvCamera& cam = cam_[kOverview];
  const double az = cam.azimuth / kRadToDeg;
  const double fwd[2] = {std::cos(az), std::sin(az)};
  const double c[3] = {cam.lookat[0] + kBackdropDistance * fwd[0],
                       cam.lookat[1] + kBackdropDistance * fwd[1], 0.5 * top};
  // box frame: x along the camera's right, y toward the camera, z up
  const double mat[9] = {fwd[1], -fwd[0], 0, -fwd[0], -fwd[1], 0, 0, 0, 1};
  double R[9];
  mju_transpose(R, mat, 3, 3);  // columns = box axes in world
  const double size[3] = {2 * kBackdropDistance, 10.0, 0.5 * top};
  mjvGeom* g = NewGeom();
  if (g) {
    mjv_initGeom(g, mjGEOM_BOX, size, c, R, kHazeRgba);
    g->category = mjCAT_DECOR;
    g->emission = 0.2f;
  }
}

void FrameRenderer::CaptureSky() {
  // the overview with the whole wall and nothing else: what the wall looks like at every pixel.
  // The overview camera follows the system, and the wall, its lights and its fog move with it, so
  // this image holds for every frame (the altitude of the lookat point changes by metres)
  capturing_sky_ = true;
  Overlay none;
  RenderView(kOverview, none);
  capturing_sky_ = false;
  std::vector<unsigned char> sky(static_cast<size_t>(width_) * height_ * 4);
  gl_read_pixels_(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, sky.data());
  sky_ = std::move(sky);
  // each row's spans outside the insets (with their frames)
  const int border = std::max(1, static_cast<int>(std::lround(2 * scale_)));
  sky_spans_.assign(height_, {});
  for (int y = 0; y < height_; ++y) {
    std::vector<std::pair<int, int>> cuts;
    for (View v : {kBalloon, kSail, kMap}) {
      const mjrRect& r = rects_[v];
      if (y >= r.bottom - border && y < r.bottom + r.height + border) {
        cuts.push_back({r.left - border, r.left + r.width + border});
      }
    }
    std::sort(cuts.begin(), cuts.end());
    int x = 0;
    for (const auto& [c0, c1] : cuts) {
      if (c0 > x) sky_spans_[y].push_back({x, std::min(c0, width_)});
      x = std::max(x, c1);
    }
    if (x < width_) sky_spans_[y].push_back({x, width_});
  }
}

void FrameRenderer::PasteSky(std::vector<unsigned char>& rgba) const {
  // where the overview drew nothing (RGBA still mjr_render's clear, 0 0 0 0) the captured wall;
  // where only the plumb line (the overview's one translucent colour, alpha a, blended twice by
  // mjr_render's two transparent passes) lay over the clear, the wall's share (1 - a)^2 that the
  // blends would have kept: its alpha is then a^2 (2 - a) < 1/2, while translucent over anything
  // opaque is >= 1 - a + a^2 >= 3/4. The insets are skipped: they are drawn over the overview, and
  // their black backgrounds are cleared the same way
  const double a = kPlumbRgba[3], keep = (1 - a) * (1 - a);
  const size_t w = static_cast<size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    unsigned char* row = rgba.data() + 4 * w * y;
    const unsigned char* sky = sky_.data() + 4 * w * y;
    for (const auto& [x0, x1] : sky_spans_[y]) {
      for (int x = x0; x < x1; ++x) {
        unsigned char* px = row + 4 * x;
        uint32_t v;
        std::memcpy(&v, px, 4);
        if (v == 0) {
          std::memcpy(px, sky + 4 * x, 4);  // the wall's alpha is 255
        } else if (px[3] < 128) {
          for (int c = 0; c < 3; ++c) {
            const long s = px[c] + std::lround(keep * sky[4 * x + c]);
            px[c] = static_cast<unsigned char>(std::min(255L, s));
          }
        }
      }
    }
  }
}

void FrameRenderer::ThinTether() {
  for (int i = 0; i < scn_.ngeom; ++i) {
    mjvGeom& g = scn_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m_->ngeom &&
        tether_geom_[static_cast<size_t>(g.objid)] && g.type == mjGEOM_CAPSULE) {
      g.size[0] = g.size[1] = static_cast<float>(kSailViewTetherRadius);
    }
  }
}

void FrameRenderer::AddCurvedTether(const Overlay& o) {
  // world (shifted) coordinates of a paper-frame point
  auto world = [&](const Vec3& p_P, double out[3]) {
    const Vec3 w = PaperToWorld(p_P);
    out[0] = WorldX(w[0]);
    out[1] = w[1];
    out[2] = w[2];
  };
  // the chord from the balloon to the sail, dashed: what the controller observes
  double a[3], b[3];
  world(o.tether_P.front(), a);
  world(o.tether_P.back(), b);
  constexpr int kDashes = 30;
  for (int i = 0; i < kDashes; ++i) {
    const double f0 = (i + 0.0) / kDashes, f1 = (i + 0.5) / kDashes;
    double p0[3], p1[3];
    for (int k = 0; k < 3; ++k) {
      p0[k] = a[k] + f0 * (b[k] - a[k]);
      p1[k] = a[k] + f1 * (b[k] - a[k]);
    }
    AddLine(p0, p1, kChordRgba);
  }
  // the tether through its nodes, its bow exaggerated, labelled at the middle node
  const std::vector<Vec3> drawn = ExaggerateBow(o.tether_P, style_.tether_bow_gain);
  for (size_t i = 1; i < drawn.size(); ++i) {
    world(drawn[i - 1], a);
    world(drawn[i], b);
    AddLine(a, b, kTetherRgba);
  }
  world(drawn[drawn.size() / 2], a);
  char label[64];
  std::snprintf(label, sizeof label, "  tether, bow drawn %gx", style_.tether_bow_gain);
  AddLabel(a, label);
}

int FrameRenderer::LineThickness() const {
  return std::max(1, static_cast<int>(std::lround(2 * scale_)));
}

void FrameRenderer::SubmitBowPanel() {
  if (panel_.width <= 0) return;
  plot_scale_ = BowPanelScale(bow_.max_offset);
  const int border = std::max(1, static_cast<int>(std::lround(2 * scale_)));
  mjr_rectangle({panel_.left - border, panel_.bottom - border, panel_.width + 2 * border,
                 panel_.height + 2 * border},
                0.85f, 0.85f, 0.85f, 1.0f);
  mjr_rectangle(panel_, 0.0f, 0.0f, 0.0f, 1.0f);
  Text(mjGRID_TOPLEFT, panel_, title_);
  if (!text_) return;  // gl_text: no axis labels (header comment)
  const int ch = con_.charHeight;
  auto label = [&](int x, int y, const char* t) { pending_labels_.push_back({false, x, y, t}); };
  char text[64];
  const int top = plot_.bottom + plot_.height;
  std::snprintf(text, sizeof text, "%.1f km", bow_.altitude.front() / 1000);
  label(plot_.left + 2, top - ch - 2, text);
  std::snprintf(text, sizeof text, "%.1f km", bow_.altitude.back() / 1000);
  label(plot_.left + 2, plot_.bottom + 2, text);
  label(legend_x_[0] + ch + kOverlayPad, top - ch - 2, "east");
  label(legend_x_[1] + ch + kOverlayPad, top - ch - 2, "north");
  // the scale under the plot's edges and its centre, the chord
  const int row = panel_.bottom + kOverlayPad;
  std::snprintf(text, sizeof text, "-%g", plot_scale_);
  label(plot_.left, row, text);
  label(plot_.left + plot_.width / 2 - TextWidth("0") / 2, row, "0");
  std::snprintf(text, sizeof text, "+%g m", plot_scale_);
  label(plot_.left + plot_.width - TextWidth(text), row, text);
}

void FrameRenderer::PaintBowLegend(std::vector<unsigned char>& rgba) const {
  const int ch = con_.charHeight;
  const int y = plot_.bottom + plot_.height - 2 - ch / 2;
  const unsigned char* colours[2] = {kBowEastRgb, kBowNorthRgb};
  for (int k = 0; k < 2; ++k) {
    PaintPanelLine(rgba, width_, height_, panel_, legend_x_[k], y, legend_x_[k] + ch - 2, y,
                   LineThickness(), colours[k]);
  }
}

bool FrameRenderer::BowPlot(mjrRect* plot, double* scale) const {
  if (!plotted_) return false;
  *plot = plot_;
  *scale = plot_scale_;
  return true;
}

void FrameRenderer::AddSailDecor(const Overlay& o) {
  // model geoms: the fixed rudder becomes a ghost, the tether is drawn thin
  ThinTether();
  for (int i = 0; i < scn_.ngeom; ++i) {
    mjvGeom& g = scn_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid == geom_rudder_) {
      std::memcpy(g.rgba, kGhostRgba, sizeof kGhostRgba);
    }
  }
  // deflected rudder: the model's rudder box turned about the hinge's vertical axis (the sail
  // body's z, world up while the sail is level) by rudder_gain * delta. delta > 0 turns the
  // trailing edge toward the sail's -y_S side in MuJoCo's frame (south for psi = 0): the side force
  // A_R ~ (delta + beta_S) then points north and gives the positive yaw moment of aero.h
  const double angle = std::clamp(style_.rudder_gain * o.delta, -1.2, 1.2);
  const mjtNum* R = d_->xmat + 9 * body_sail_;  // sail body frame in world
  const mjtNum* h = d_->site_xpos + 3 * site_hinge_;
  double off_l[3];  // rudder centre from the hinge, sail body frame
  for (int i = 0; i < 3; ++i)
    off_l[i] = m_->geom_pos[3 * geom_rudder_ + i] - m_->site_pos[3 * site_hinge_ + i];
  const double c = std::cos(angle), s = std::sin(angle);
  const double Rz[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  double Rl[9], off_w[3], pos[3], mat[9];
  mju_mulMatMat(Rl, R, Rz, 3, 3, 3);  // rudder frame in world
  mju_mulMatVec(off_w, Rl, off_l, 3, 3);
  for (int i = 0; i < 3; ++i) pos[i] = h[i] + off_w[i];
  // the model's rudder geom frame is the body frame turned by geom_quat
  double Rg[9];
  mju_quat2Mat(Rg, m_->geom_quat + 4 * geom_rudder_);
  mju_mulMatMat(mat, Rl, Rg, 3, 3, 3);
  mjvGeom* g = NewGeom();
  if (!g) return;
  const double* sz = m_->geom_size + 3 * geom_rudder_;
  mjv_initGeom(g, mjGEOM_BOX, sz, pos, mat, kRudderRgba);
  g->category = mjCAT_DECOR;
}

void FrameRenderer::AddMapDecor(const Overlay&) {
  const mjvCamera& cam = cam_[kMap];
  const double half_h = map_half_h_;
  const double half_w = half_h * rects_[kMap].width / rects_[kMap].height;
  // grid lines, fixed on the ground (true world coordinates, multiples of kMapGrid)
  const double x0 = cam.lookat[0] + shift_x_, y0 = cam.lookat[1];
  for (double gx = kMapGrid * std::floor((x0 - half_w) / kMapGrid); gx <= x0 + half_w;
       gx += kMapGrid) {
    const double a[3] = {WorldX(gx), y0 - half_h, 1.0}, b[3] = {WorldX(gx), y0 + half_h, 1.0};
    AddLine(a, b, kGridRgba);
  }
  for (double gy = kMapGrid * std::floor((y0 - half_h) / kMapGrid); gy <= y0 + half_h;
       gy += kMapGrid) {
    const double a[3] = {WorldX(x0 - half_w), gy, 1.0}, b[3] = {WorldX(x0 + half_w), gy, 1.0};
    AddLine(a, b, kGridRgba);
  }
  AddTrack(2.0, x0 - 1.2 * half_w, x0 + 1.2 * half_w, 2 * half_w);
  const mjtNum* pb = d_->xpos + 3 * body_balloon_;
  const mjtNum* ps = d_->xpos + 3 * body_sail_;
  const double r = kMapMarker * cam.distance;
  const double gb[3] = {pb[0], pb[1], 3.0}, gs[3] = {ps[0], ps[1], 3.0};
  AddSphere(gb, r, kBalloonRgba, nullptr);
  AddSphere(gs, 0.7 * r, kSailRgba, nullptr);
  // labels beside the markers: the balloon's on the north side, the sail's on the south side
  const double side = gs[1] <= gb[1] ? 1.0 : -1.0;
  const double lb[3] = {gb[0] + 1.5 * r, gb[1] + side * 3 * r, 4.0};
  const double ls[3] = {gs[0] + 1.5 * r, gs[1] - side * 3 * r, 4.0};
  AddLabel(lb, "balloon");
  AddLabel(ls, "sail");
}

void FrameRenderer::AddTrack(double z, double x_min, double x_max, double ahead) {
  if (track_.empty()) return;
  // the points with x_min <= x <= x_max (true world x) and their neighbours, evenly thinned to at
  // most kTrackMaxSegments: every line is a draw call with its own state changes, expensive in a
  // software rasterizer
  const int n = static_cast<int>(track_.size());
  int first = 0, last = n - 1;
  while (first < n - 1 && track_[first + 1].x < x_min) ++first;
  while (last > first && track_[last - 1].x > x_max) --last;
  const int stride = std::max(1, (last - first + kTrackMaxSegments - 1) / kTrackMaxSegments);
  std::vector<int> idx;
  for (int i = last; i >= first; i -= stride) idx.push_back(i);  // from the newest backwards
  if (idx.back() != first) idx.push_back(first);
  for (size_t k = 1; k < idx.size(); ++k) {
    const TrackPoint& p = track_[idx[k]];
    const TrackPoint& q = track_[idx[k - 1]];
    const double a[3] = {WorldX(p.x), p.y, z}, b[3] = {WorldX(q.x), q.y, z};
    AddLine(a, b, kTrackRgba);
    if (!std::isnan(p.y_d) && !std::isnan(q.y_d)) {
      const double c[3] = {WorldX(p.x), p.y_d, z}, e[3] = {WorldX(q.x), q.y_d, z};
      AddLine(c, e, kOrbitRgba);
    }
  }
  // the current desired orbit, ahead of the balloon (east, the direction of flight)
  const TrackPoint& now = track_.back();
  if (!std::isnan(now.y_d)) {
    const double a[3] = {WorldX(now.x), now.y_d, z}, b[3] = {WorldX(now.x) + ahead, now.y_d, z};
    AddLine(a, b, kOrbitRgba);
  }
}

void FrameRenderer::PlaceGround(View v, const double lookat[3]) {
  if (geom_ground_ < 0) return;
  for (int i = 0; i < scn_.ngeom; ++i) {
    mjvGeom& g = scn_.geoms[i];
    if (g.objtype != mjOBJ_GEOM || g.objid != geom_ground_) continue;
    for (int k = 0; k < 2; ++k) {
      // lookat is in the shifted frame, whose origin is a whole number of periods from the true one
      g.pos[k] = static_cast<float>(
          ground_period_ > 0 ? ground_period_ * std::round(lookat[k] / ground_period_) : lookat[k]);
    }
    // seen from straight above the plain ground is lit fully: darker, so the tracks stand out
    if (v == kMap && !style_.textures) {
      for (int k = 0; k < 3; ++k) g.rgba[k] *= 0.55f;
    }
  }
}

void FrameRenderer::SetClip(double znear, double zfar) {
  // mjv_updateScene derives the frustum from vis.map.znear * stat.extent; rescale it so the field
  // of view is kept
  for (mjvGLCamera& c : scn_.camera) {
    const float k = static_cast<float>(znear / c.frustum_near);
    c.frustum_bottom *= k;
    c.frustum_top *= k;
    c.frustum_center *= k;
    c.frustum_near = static_cast<float>(znear);
    c.frustum_far = static_cast<float>(zfar);
  }
}

mjvGeom* FrameRenderer::NewGeom() {
  if (scn_.ngeom >= scn_.maxgeom) return nullptr;
  return scn_.geoms + scn_.ngeom++;
}

void FrameRenderer::AddLine(const double a[3], const double b[3], const float rgba[4]) {
  if (std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) < 1e-9) return;
  Line l;
  for (int i = 0; i < 3; ++i) {
    l.a[i] = static_cast<float>(a[i]);
    l.b[i] = static_cast<float>(b[i]);
  }
  l.rgba = rgba;
  lines_.push_back(l);
}

void FrameRenderer::DrawLines() {
  if (lines_.empty()) return;
  // what mjr_render does for an mjGEOM_LINE (render_gl3.c, renderGeom), for all lines of a colour
  // in one draw: unlit, 3 * linewidth pixels wide (MuJoCo 2.2.2 ignores the geom's size for the
  // width), in the camera's projection and fog that mjr_render leaves set; opaque colours first
  // with depth writes, then translucent ones twice without (mjr_render's two transparent passes)
  std::vector<const float*> colours;
  for (const Line& l : lines_) {
    if (std::find(colours.begin(), colours.end(), l.rgba) == colours.end()) {
      colours.push_back(l.rgba);
    }
  }
  glf_.disable(GL_LIGHTING);
  glf_.line_width(3 * con_.lineWidth);
  glf_.bind_buffer(GL_ARRAY_BUFFER, 0);
  glf_.enable_client_state(GL_VERTEX_ARRAY);
  std::vector<float>& xyz = line_xyz_;
  auto draw = [&](const float* rgba) {
    xyz.clear();
    for (const Line& l : lines_) {
      if (l.rgba != rgba) continue;
      xyz.insert(xyz.end(), l.a, l.a + 3);
      xyz.insert(xyz.end(), l.b, l.b + 3);
    }
    glf_.vertex_pointer(3, GL_FLOAT, 0, xyz.data());
    glf_.color4fv(rgba);
    glf_.draw_arrays(GL_LINES, 0, static_cast<int>(xyz.size() / 3));
  };
  for (const float* c : colours) {
    if (c[3] >= 0.995f) draw(c);  // mjr_render's test for a transparent geom
  }
  bool translucent = false;
  for (const float* c : colours) translucent |= c[3] < 0.995f;
  if (translucent) {
    glf_.depth_mask(GL_FALSE);
    glf_.enable(GL_BLEND);
    glf_.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int pass = 0; pass < 2; ++pass) {
      for (const float* c : colours) {
        if (c[3] < 0.995f) draw(c);
      }
    }
    glf_.depth_mask(GL_TRUE);
    glf_.disable(GL_BLEND);
  }
  glf_.disable_client_state(GL_VERTEX_ARRAY);
  glf_.line_width(con_.lineWidth);
  glf_.enable(GL_LIGHTING);
  lines_.clear();
}

void FrameRenderer::AddSphere(const double p[3], double radius, const float rgba[4],
                              const char* label) {
  mjvGeom* g = NewGeom();
  if (!g) return;
  const double size[3] = {radius, radius, radius};
  mjv_initGeom(g, mjGEOM_SPHERE, size, p, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.35f;
  if (label && text_) AddLabel(p, label);
  if (label && !text_) std::snprintf(g->label, sizeof g->label, "%s", label);
}

void FrameRenderer::AddArrow(const double a[3], const double b[3], double radius,
                             const float rgba[4]) {
  double dir[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = mju_normalize3(dir);
  if (len < 1e-9) return;
  mjvGeom* g = NewGeom();
  if (!g) return;
  // an arrow runs from pos along its z axis for size[2]
  const double size[3] = {radius, radius, len};
  mjv_initGeom(g, mjGEOM_ARROW, size, a, nullptr, rgba);
  FrameFromZ(dir, g->mat);
  g->category = mjCAT_DECOR;
  g->emission = 0.3f;
}

void FrameRenderer::AddLabel(const double p[3], const char* label) {
  if (text_) {
    labels_.push_back({{p[0], p[1], p[2]}, label});
    return;
  }
  // gl_text: MuJoCo draws it, carried by an invisible point
  mjvGeom* g = NewGeom();
  if (!g) return;
  const double size[3] = {1e-3, 1e-3, 1e-3};
  mjv_initGeom(g, mjGEOM_SPHERE, size, p, nullptr, kInvisible);
  g->category = mjCAT_DECOR;
  std::snprintf(g->label, sizeof g->label, "%s", label);
}

void FrameRenderer::PlaceLabels(View v) {
  // where mjr_render would draw them (glRasterPos3f: window coordinates of the point, nothing when
  // it is outside the view volume); painted after the readback, over the lines drawn after
  // mjr_render, as mjr_render draws labels last
  const mjvGLCamera& c = glcam_[v];
  const mjrRect& r = rects_[v];
  for (const Label& l : labels_) {
    double rel[3], right[3];
    const double f[3] = {c.forward[0], c.forward[1], c.forward[2]};
    const double u[3] = {c.up[0], c.up[1], c.up[2]};
    for (int i = 0; i < 3; ++i) rel[i] = l.p[i] - c.pos[i];
    mju_cross(right, f, u);
    const double zc = mju_dot3(rel, f);
    if (zc < c.frustum_near || zc > c.frustum_far) continue;
    const double xc = mju_dot3(rel, right) * c.frustum_near / zc;
    const double yc = mju_dot3(rel, u) * c.frustum_near / zc;
    const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
    const double half_w = half_h * r.width / r.height;
    const double nx = (xc - c.frustum_center) / half_w;
    const double ny = (yc - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_h;
    if (std::fabs(nx) > 1 || std::fabs(ny) > 1) continue;
    const double wx = r.left + 0.5 * (nx + 1) * r.width, wy = r.bottom + 0.5 * (ny + 1) * r.height;
    // Mesa truncates raster positions with an epsilon of 1e-4 pixels (main/drawpix.c, Bitmap);
    // the position computed in double instead of the GL's float can still differ by ~1e-4 pixels,
    // so a label may sit one pixel off where its position is that close to a whole pixel
    constexpr double kEps = 1e-4;
    pending_labels_.push_back({v == kOverview, static_cast<int>(std::floor(wx + kEps)),
                               static_cast<int>(std::floor(wy + kEps)), l.text});
  }
  labels_.clear();
}

void ToRgbTopDown(const std::vector<unsigned char>& rgba_bottom_up, int width, int height,
                  std::vector<unsigned char>& rgb_top_down) {
  const size_t w = static_cast<size_t>(width);
  if (rgba_bottom_up.size() != w * height * 4) {
    throw std::invalid_argument("ToRgbTopDown: the frame is not width * height * 4 bytes");
  }
  rgb_top_down.resize(w * height * 3);
  for (int r = 0; r < height; ++r) {
    const unsigned char* src = rgba_bottom_up.data() + 4 * w * (height - 1 - r);
    unsigned char* dst = rgb_top_down.data() + 3 * w * r;
    for (size_t c = 0; c < w; ++c) {
      dst[3 * c] = src[4 * c];
      dst[3 * c + 1] = src[4 * c + 1];
      dst[3 * c + 2] = src[4 * c + 2];
    }
  }
}

bool FrameRenderer::Project(View v, const double p_W[3], double* col, double* row) const {
  if (v < 0 || v >= kNumViews || !rendered_[v]) return false;
  const mjvGLCamera& c = glcam_[v];
  const mjrRect& r = rects_[v];
  const double p[3] = {WorldX(p_W[0]), p_W[1], p_W[2]};
  double rel[3], right[3];
  const double f[3] = {c.forward[0], c.forward[1], c.forward[2]};
  const double u[3] = {c.up[0], c.up[1], c.up[2]};
  for (int i = 0; i < 3; ++i) rel[i] = p[i] - c.pos[i];
  mju_cross(right, f, u);
  const double zc = mju_dot3(rel, f);
  if (zc <= c.frustum_near) return false;
  const double xc = mju_dot3(rel, right) * c.frustum_near / zc;
  const double yc = mju_dot3(rel, u) * c.frustum_near / zc;
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * r.width / r.height;
  const double nx = (xc - c.frustum_center) / half_w;
  const double ny = (yc - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_h;
  if (std::fabs(nx) > 1 || std::fabs(ny) > 1) return false;
  *col = r.left + 0.5 * (nx + 1) * r.width;
  *row = height_ - (r.bottom + 0.5 * (ny + 1) * r.height);
  return true;
}

}  // namespace stratosat
