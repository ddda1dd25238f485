#include "bench/render/frame_renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "bench/render/digit_font.hpp"

namespace sidestep::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

void set_color(const Rgba& c) { glColor4ub(c.r, c.g, c.b, c.a); }
void vertex(const Vec2& p) { glVertex2d(p.x(), p.y()); }

int circle_segments(double radius_px) {
  return std::clamp(static_cast<int>(radius_px), 16, 64);
}

/// Draws in world coordinates; knows the world size of one pixel for pixel-sized marks.
struct Painter {
  double m_per_px = 1.0;

  void disc(const Vec2& c, double r, const Rgba& color) const {
    if (!(r > 0.0)) return;
    const int n = circle_segments(r / m_per_px);
    set_color(color);
    glBegin(GL_TRIANGLE_FAN);
    vertex(c);
    for (int i = 0; i <= n; ++i) {
      const double a = 2.0 * kPi * i / n;
      glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    glEnd();
  }

  void ring(const Vec2& c, double r, const Rgba& color, double width_px) const {
    if (!(r > 0.0)) return;
    const int n = circle_segments(r / m_per_px);
    set_color(color);
    glLineWidth(static_cast<float>(width_px));
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    glEnd();
  }

  void polyline(const std::vector<Vec2>& pts, const Rgba& color, double width_px,
                bool closed = false) const {
    if (pts.size() < 2) return;
    set_color(color);
    glLineWidth(static_cast<float>(width_px));
    glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
    for (const Vec2& p : pts) vertex(p);
    glEnd();
  }

  void segment(const Vec2& a, const Vec2& b, const Rgba& color, double width_px) const {
    set_color(color);
    glLineWidth(static_cast<float>(width_px));
    glBegin(GL_LINES);
    vertex(a);
    vertex(b);
    glEnd();
  }

  /// A convex polygon, filled (triangle fan from its first corner).
  void convex_fill(const std::vector<Vec2>& pts, const Rgba& color) const {
    if (pts.size() < 3) return;
    set_color(color);
    glBegin(GL_TRIANGLE_FAN);
    for (const Vec2& p : pts) vertex(p);
    glEnd();
  }

  void arrow(const Vec2& from, const Vec2& to, const Rgba& color, double width_px) const {
    const Vec2 d = to - from;
    const double len = d.norm();
    if (!(len > 2.0 * m_per_px)) return;
    segment(from, to, color, width_px);
    const Vec2 u = d / len;
    const Vec2 n(-u.y(), u.x());
    const double head = std::min(0.3 * len, 8.0 * m_per_px);
    segment(to, to - head * u + 0.5 * head * n, color, width_px);
    segment(to, to - head * u - 0.5 * head * n, color, width_px);
  }

  /// `text` with its lower-left corner at world point `at`, cells of `cell_px` pixels.
  void text(const Vec2& at, const std::string& text, int cell_px, const Rgba& color) const {
    const double cell = cell_px * m_per_px;
    set_color(color);
    glBegin(GL_QUADS);
    for (std::size_t k = 0; k < text.size(); ++k) {
      const auto g = glyph_for(text[k]);
      if (!g) continue;
      const double x0 = at.x() + static_cast<double>(k) * kGlyphAdvance * cell;
      for (int row = 0; row < kGlyphRows; ++row) {
        for (int col = 0; col < kGlyphColumns; ++col) {
          if (!glyph_cell(*g, col, row)) continue;
          const double x = x0 + col * cell;
          const double y = at.y() + (kGlyphRows - 1 - row) * cell;
          glVertex2d(x, y);
          glVertex2d(x + cell, y);
          glVertex2d(x + cell, y + cell);
          glVertex2d(x, y + cell);
        }
      }
    }
    glEnd();
  }
};

bool finite_range(const Scan& scan, double r) {
  return std::isfinite(r) && r >= scan.range_min && r <= scan.range_max;
}

Vec2 beam_end(const Scan& scan, std::size_t i, double r) {
  const Pose2& s = scan.sensor_pose;
  const double a = s.theta + scan.angle(i);
  return Vec2(s.x + r * std::cos(a), s.y + r * std::sin(a));
}

/// Indices of the points to keep so that dropping the others moves the outline by at most
/// `tolerance` (Douglas-Peucker, distances to the kept segment). Keeps the first and last
/// point.
std::vector<std::size_t> simplify_outline(std::span<const Vec2> pts, double tolerance) {
  std::vector<std::size_t> keep;
  if (pts.size() <= 2) {
    for (std::size_t i = 0; i < pts.size(); ++i) keep.push_back(i);
    return keep;
  }
  std::vector<bool> kept(pts.size(), false);
  kept.front() = kept.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, pts.size() - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const Vec2 d = pts[b] - pts[a];
    const double len2 = d.squaredNorm();
    double worst = -1.0;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      // Distance to the segment, not its line: a path that turns back keeps its tip.
      const Vec2 w = pts[i] - pts[a];
      const double t = len2 > 0.0 ? std::clamp(w.dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (w - t * d).norm();
      if (dist > worst) {
        worst = dist;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      kept[worst_i] = true;
      spans.push_back({a, worst_i});
      spans.push_back({worst_i, b});
    }
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (kept[i]) keep.push_back(i);
  return keep;
}

void draw_scan(const Painter& p, const Scan& scan, const RenderOptions& o) {
  const Vec2 origin(scan.sensor_pose.x, scan.sensor_pose.y);
  if (o.draw_scan_area && scan.size() >= 2) {
    // Beams with no return (+inf) reach range_max; invalid ones (NaN) are left out. The
    // outline is simplified to half a pixel: 751 thin triangles cost llvmpipe twice as
    // much as the rest of the frame, a few dozen look the same.
    std::vector<Vec2> outline;
    outline.reserve(scan.size());
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double r = scan.ranges[i];
      if (std::isnan(r)) continue;
      outline.push_back(beam_end(scan, i, finite_range(scan, r) ? r : scan.range_max));
    }
    set_color(colors::scan_area);
    glBegin(GL_TRIANGLE_FAN);
    vertex(origin);
    for (std::size_t i : simplify_outline(outline, 0.5 * p.m_per_px)) vertex(outline[i]);
    glEnd();
  }
  if (o.draw_scan_beams) {
    set_color(colors::scan_beam);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!finite_range(scan, scan.ranges[i])) continue;
      vertex(origin);
      vertex(beam_end(scan, i, scan.ranges[i]));
    }
    glEnd();
  }
}

/// One 2 px dot per finite return. Neighbouring beams often end in the same pixel (at
/// 800 x 600 over a 20 m map, 0.36 deg apart within 3 m); only the first return in each
/// pixel of a run is drawn, which roughly halves the points llvmpipe has to set up.
void draw_scan_hits(const Painter& p, const Scan& scan, const Vec2& view_min) {
  set_color(colors::scan_hit);
  glPointSize(2.0f);
  glBegin(GL_POINTS);
  std::int64_t last_col = std::numeric_limits<std::int64_t>::min(), last_row = last_col;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!finite_range(scan, scan.ranges[i])) continue;
    const Vec2 hit = beam_end(scan, i, scan.ranges[i]);
    const auto col = static_cast<std::int64_t>(std::floor((hit.x() - view_min.x()) / p.m_per_px));
    const auto row = static_cast<std::int64_t>(std::floor((hit.y() - view_min.y()) / p.m_per_px));
    if (col == last_col && row == last_row) continue;
    last_col = col;
    last_row = row;
    vertex(hit);
  }
  glEnd();
}

/// `pts` without the points that move the line by at most half a pixel: a trail or a
/// path of hundreds of points draws as a few dozen wide-line segments.
std::vector<Vec2> simplified_polyline(std::span<const Vec2> pts, double m_per_px) {
  std::vector<Vec2> out;
  const std::vector<std::size_t> keep = simplify_outline(pts, 0.5 * m_per_px);
  out.reserve(keep.size());
  for (std::size_t i : keep) out.push_back(pts[i]);
  return out;
}

void draw_map(const Painter& p, const bench::MapView& map, const RenderOptions& o) {
  for (const auto& box : map.boxes) p.convex_fill(box, colors::static_box);
  for (const auto& c : map.circles) p.disc(c.center, c.radius, colors::static_box);
  for (const auto& wall : map.wall_polylines) p.polyline(wall, colors::wall, o.wall_width_px);
}

void draw_agents(const Painter& p, const std::vector<bench::AgentView>& agents,
                 const RenderOptions& o) {
  for (const auto& a : agents) {
    if (a.kind == "person") {
      p.ring(a.position, a.radius, colors::person_body, o.line_width_px);
      for (const auto& leg : a.legs) p.disc(leg.center, leg.radius, colors::person_leg);
      if (a.legs.empty()) p.disc(a.position, a.radius, colors::person_leg);
    } else if (a.polygon.size() >= 3) {
      p.convex_fill(a.polygon, colors::moving_obstacle);
    } else {
      p.disc(a.position, a.radius, colors::moving_obstacle);
    }
  }
}

void draw_perceived(const Painter& p, const planner::ObstacleSet& set, const RenderOptions& o) {
  for (const auto& poly : set.polygons) {
    if (poly.vertices.size() == 1) {
      p.disc(poly.vertices.front(), 2.0 * p.m_per_px, colors::perceived_polygon);
    } else {
      p.polyline(poly.vertices, colors::perceived_polygon, o.line_width_px,
                 poly.vertices.size() > 2);
    }
  }
  for (const auto& s : set.segments) {
    p.segment(s.first_point, s.last_point, colors::perceived_segment, o.line_width_px);
  }
  for (const auto& c : set.circles) {
    const Rgba color = c.dynamic ? colors::track_dynamic : colors::track_static;
    p.ring(c.center, c.radius, color, 1.0);
    if (c.true_radius > 0.0 && c.true_radius < c.radius) {
      p.ring(c.center, c.true_radius, color, o.line_width_px);
    }
    if (c.dynamic) p.arrow(c.center, c.center + o.velocity_arrow_s * c.velocity, color, 2.0);
    if (c.id >= 0) {
      const double off = 0.71 * std::max(c.radius, 4.0 * p.m_per_px);
      p.text(c.center + Vec2(off, off), std::to_string(c.id), o.label_cell_px,
             colors::track_label);
    }
  }
}

void draw_band(const Painter& p, const std::vector<planner::TimedPose>& band) {
  if (band.empty()) return;
  const double t_end = band.back().t;
  auto color_at = [t_end](double t) {
    return lerp(colors::band_early, colors::band_late, t_end > 0.0 ? t / t_end : 0.0);
  };
  glLineWidth(2.0f);
  glBegin(GL_LINE_STRIP);
  for (const auto& pose : band) {
    set_color(color_at(pose.t));
    vertex(pose.position);
  }
  glEnd();
  const double tick = 6.0 * p.m_per_px;
  for (const auto& pose : band) {
    const Rgba c = color_at(pose.t);
    p.disc(pose.position, 2.5 * p.m_per_px, c);
    const Vec2 dir(std::cos(pose.theta), std::sin(pose.theta));
    p.segment(pose.position, pose.position + tick * dir, c, 1.0);
  }
}

void draw_goals(const Painter& p, const std::vector<Vec2>& goals) {
  const double s = 6.0 * p.m_per_px;
  for (const Vec2& g : goals) {
    p.segment(g + Vec2(-s, -s), g + Vec2(s, s), colors::goal, 2.0);
    p.segment(g + Vec2(-s, s), g + Vec2(s, -s), colors::goal, 2.0);
    p.ring(g, 1.4 * s, colors::goal, 1.0);
  }
}

void draw_robot(const Painter& p, const bench::FrameSnapshot& s) {
  const Vec2 c(s.robot_pose.x, s.robot_pose.y);
  const double r = s.robot_radius;
  p.disc(c, r, colors::robot);
  p.ring(c, r, colors::robot_heading, 1.0);
  // The heading tick starts off the centre, so the centre pixel keeps the robot colour.
  const Vec2 dir(std::cos(s.robot_pose.theta), std::sin(s.robot_pose.theta));
  p.segment(c + 0.4 * r * dir, c + r * dir, colors::robot_heading, 2.0);
}

void include_point(ViewBox& box, bool& any, const Vec2& p) {
  if (!p.allFinite()) return;
  if (!any) {
    box.min = box.max = p;
    any = true;
    return;
  }
  box.min = box.min.cwiseMin(p);
  box.max = box.max.cwiseMax(p);
}

}  // namespace

ViewBox automatic_view(const bench::FrameSnapshot& s, double margin_m) {
  ViewBox box;
  bool any = false;
  if (s.map && (s.map->bounds_max - s.map->bounds_min).minCoeff() > 0.0) {
    include_point(box, any, s.map->bounds_min);
    include_point(box, any, s.map->bounds_max);
  } else {
    include_point(box, any, Vec2(s.robot_pose.x, s.robot_pose.y));
    for (const auto& a : s.agents) include_point(box, any, a.position);
    for (const auto& g : s.goals) include_point(box, any, g);
    for (const auto& q : s.global_path) include_point(box, any, q);
    if (s.map) {
      for (const auto& w : s.map->wall_polylines)
        for (const auto& q : w) include_point(box, any, q);
    }
  }
  const Vec2 pad = Vec2::Constant(std::max(margin_m, 0.0) + (any ? 0.0 : 5.0));
  box.min -= pad;
  box.max += pad;
  if (!((box.max - box.min).minCoeff() > 0.0)) box.max = box.min + Vec2(1.0, 1.0);
  return box;
}

ViewBox fit_aspect(const ViewBox& box, int width, int height) {
  ViewBox out = box;
  const Vec2 size = box.max - box.min;
  const double want = static_cast<double>(width) / height;  // x extent per y extent
  const Vec2 mid = 0.5 * (box.min + box.max);
  if (size.x() / size.y() < want) {
    const double half = 0.5 * size.y() * want;
    out.min.x() = mid.x() - half;
    out.max.x() = mid.x() + half;
  } else {
    const double half = 0.5 * size.x() / want;
    out.min.y() = mid.y() - half;
    out.max.y() = mid.y() + half;
  }
  return out;
}

void default_rasterizer_threads(int threads) {
  if (threads >= 0) ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

FrameRenderer::FrameRenderer(const RenderOptions& options) : options_(options) {
  if (options_.width <= 0 || options_.height <= 0 || options_.width > 8192 ||
      options_.height > 8192) {
    throw std::runtime_error("FrameRenderer: frame size must be 1..8192 px per side, got " +
                             std::to_string(options_.width) + "x" +
                             std::to_string(options_.height));
  }
  buffer_.assign(static_cast<std::size_t>(options_.width) * options_.height * 4, 0);
  // llvmpipe allocates and frees its per-frame scene (a few MB) every frame; with glibc's
  // default thresholds each frame's memory goes back to the kernel and page-faults in
  // again, which cost a third of the frame time. Keep it in the heap instead. Process-wide,
  // but only set once something renders; it changes no computed value.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  default_rasterizer_threads(options_.rasterizer_threads);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("FrameRenderer: OSMesaCreateContextExt failed");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, options_.width,
                         options_.height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("FrameRenderer: OSMesaMakeCurrent failed");
  }
  context_ = ctx;
  bound_buffer_ = buffer_.data();
}

std::vector<std::uint8_t> FrameRenderer::exchange_buffer(std::vector<std::uint8_t> next) {
  next.resize(buffer_.size());
  std::swap(buffer_, next);
  return next;
}

FrameRenderer::~FrameRenderer() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

Rgba FrameRenderer::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= options_.width || y >= options_.height) {
    throw std::out_of_range("FrameRenderer::pixel(" + std::to_string(x) + ", " +
                            std::to_string(y) + ") outside the frame");
  }
  const std::size_t i = (static_cast<std::size_t>(y) * options_.width + x) * 4;
  return Rgba{buffer_[i], buffer_[i + 1], buffer_[i + 2], buffer_[i + 3]};
}

std::optional<std::pair<int, int>> FrameRenderer::world_to_pixel(const Vec2& p) const {
  const Vec2 size = view_.max - view_.min;
  const double fx = (p.x() - view_.min.x()) / size.x() * options_.width;
  const double fy = (p.y() - view_.min.y()) / size.y() * options_.height;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < options_.width && fy < options_.height)) {
    return std::nullopt;
  }
  const int col = static_cast<int>(std::floor(fx));
  const int row_from_bottom = static_cast<int>(std::floor(fy));
  return std::make_pair(col, options_.height - 1 - row_from_bottom);
}

void FrameRenderer::render(const bench::FrameSnapshot& s) {
  auto* ctx = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() != ctx || bound_buffer_ != buffer_.data()) {
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, options_.width,
                           options_.height)) {
      throw std::runtime_error("FrameRenderer: OSMesaMakeCurrent failed");
    }
    bound_buffer_ = buffer_.data();
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image

  view_ = fit_aspect(options_.view ? *options_.view : automatic_view(s, options_.margin_m),
                     options_.width, options_.height);
  const Painter p{(view_.max.x() - view_.min.x()) / options_.width};

  glViewport(0, 0, options_.width, options_.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view_.min.x(), view_.max.x(), view_.min.y(), view_.max.y(), -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_DITHER, GL_LINE_SMOOTH, GL_POINT_SMOOTH,
                     GL_POLYGON_SMOOTH, GL_LIGHTING, GL_TEXTURE_2D}) {
    glDisable(cap);
  }
  const Rgba bg = colors::background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  if (s.scan) draw_scan(p, *s.scan, options_);
  p.polyline(simplified_polyline(s.global_path, p.m_per_px), colors::global_path,
             options_.line_width_px);
  p.polyline(simplified_polyline(s.robot_trail, p.m_per_px), colors::robot_trail,
             options_.line_width_px);
  if (s.map) draw_map(p, *s.map, options_);
  draw_agents(p, s.agents, options_);
  if (s.scan && options_.draw_scan_hits) draw_scan_hits(p, *s.scan, view_.min);
  draw_perceived(p, s.perceived, options_);
  draw_band(p, s.local_plan);
  draw_goals(p, s.goals);
  draw_robot(p, s);
  if (options_.draw_clock) {
    char clock[32];
    std::snprintf(clock, sizeof clock, "%.1f", s.time_s);
    const double cell = options_.label_cell_px * p.m_per_px;
    p.text(Vec2(view_.min.x() + 4.0 * p.m_per_px,
                view_.max.y() - 4.0 * p.m_per_px - kGlyphRows * cell),
           clock, options_.label_cell_px, colors::track_label);
  }
  glFinish();
  ++frames_rendered_;
}

}  // namespace sidestep::render
