#include "bench/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "bench/render/svg_document.hpp"

namespace sidestep::render {

namespace {

constexpr const char* kRobotColor = "#1f4fd0";
constexpr const char* kObstacleColor = "#d02020";
constexpr const char* kGridColor = "#dddddd";
constexpr const char* kSeriesColors[] = {"#1f4fd0", "#d02020", "#1a9850", "#e08000",
                                         "#7b3294", "#555555"};

/// A data range [lo, hi] that is never empty.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  /// Non-empty and non-degenerate, padded by `pad` of its span.
  Range padded(double pad, double fallback_half = 1.0) const {
    Range r = *this;
    if (r.empty()) return Range{-fallback_half, fallback_half};
    double span = r.hi - r.lo;
    if (span <= 1e-12) {
      const double h = std::max(std::abs(r.lo) * 0.1, fallback_half);
      return Range{r.lo - h, r.hi + h};
    }
    return Range{r.lo - pad * span, r.hi + pad * span};
  }
};

/// A plotting area in pixels and the data range it shows.
struct Axes {
  double left, top, width, height;  // [px]
  Range x, y;
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double py(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
};

/// Round-number ticks inside [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5) {
  std::vector<double> ticks;
  const double span = hi - lo;
  if (!(span > 0.0)) return ticks;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

int tick_decimals(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 1;
  const double step = ticks[1] - ticks[0];
  return std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 4);
}

/// `x_categories` (optional): x ticks at 0, 1, ... labelled by these instead of numbers.
void draw_axes(SvgDocument& doc, const Axes& a, const std::string& x_label,
               const std::string& y_label, bool x_tick_labels = true,
               const std::vector<std::string>& x_categories = {}) {
  std::vector<double> xt = nice_ticks(a.x.lo, a.x.hi);
  if (!x_categories.empty()) {
    xt.clear();
    for (std::size_t i = 0; i < x_categories.size(); ++i) xt.push_back(static_cast<double>(i));
  }
  const auto yt = nice_ticks(a.y.lo, a.y.hi);
  const int xd = tick_decimals(xt), yd = tick_decimals(yt);
  SvgStyle grid{kGridColor, 1.0, "none", "", "grid"};
  SvgStyle tick{"black", 1.0, "none", "", ""};
  for (std::size_t i = 0; i < xt.size(); ++i) {
    const double v = xt[i];
    doc.line(a.px(v), a.top, a.px(v), a.top + a.height, grid);
    doc.line(a.px(v), a.top + a.height, a.px(v), a.top + a.height + 4, tick);
    const std::string label = x_categories.empty() ? svg_number(v, xd) : x_categories[i];
    if (x_tick_labels) doc.text(a.px(v), a.top + a.height + 16, label, 11, "middle");
  }
  for (double v : yt) {
    doc.line(a.left, a.py(v), a.left + a.width, a.py(v), grid);
    doc.line(a.left - 4, a.py(v), a.left, a.py(v), tick);
    doc.text(a.left - 6, a.py(v) + 4, svg_number(v, yd), 11, "end");
  }
  doc.rect(a.left, a.top, a.width, a.height, SvgStyle{"black", 1.0, "none", "", "frame"});
  if (!x_label.empty() && x_tick_labels) {
    doc.text(a.left + a.width / 2, a.top + a.height + 32, x_label, 12, "middle");
  }
  if (!y_label.empty()) {
    doc.text(a.left - 42, a.top + a.height / 2, y_label, 12, "middle", -90.0);
  }
}

std::vector<std::pair<double, double>> to_px(const Axes& a, const std::vector<Vec2>& pts) {
  std::vector<std::pair<double, double>> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.emplace_back(a.px(p.x()), a.py(p.y()));
  return out;
}

/// Axes over `data` with one metre on x as long as one metre on y, centred in the box.
Axes equal_axes(double left, double top, double width, double height, Range x, Range y) {
  const double sx = width / (x.hi - x.lo), sy = height / (y.hi - y.lo);
  const double s = std::min(sx, sy);
  const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
  const double hx = 0.5 * width / s, hy = 0.5 * height / s;
  return Axes{left, top, width, height, Range{cx - hx, cx + hx}, Range{cy - hy, cy + hy}};
}

constexpr double kPanelW = 460, kPanelH = 400;

void draw_trajectory_panel(SvgDocument& doc, const TrajectoryPanel& p, double ox, double oy) {
  Range x, y;
  for (const auto& s : p.series)
    for (const auto& q : s.samples) {
      x.add(q.position.x() - s.radius);
      x.add(q.position.x() + s.radius);
      y.add(q.position.y() - s.radius);
      y.add(q.position.y() + s.radius);
    }
  for (const auto& w : p.walls)
    for (const auto& q : w) {
      x.add(q.x());
      y.add(q.y());
    }
  for (const auto& g : p.goals) {
    x.add(g.x());
    y.add(g.y());
  }
  const Axes a = equal_axes(ox + 60, oy + 30, kPanelW - 80, kPanelH - 100, x.padded(0.05),
                            y.padded(0.05));
  doc.text(ox + kPanelW / 2, oy + 18, p.title, 13, "middle");
  draw_axes(doc, a, "x [m]", "y [m]");
  for (const auto& w : p.walls) {
    doc.polyline(to_px(a, w), SvgStyle{"#444444", 2.0, "none", "", "wall"});
  }
  const double scale = a.width / (a.x.hi - a.x.lo);  // px per metre
  for (const auto& s : p.series) {
    const char* color = s.is_robot ? kRobotColor : kObstacleColor;
    const std::string cls = s.is_robot ? "footprint robot" : "footprint obstacle";
    std::vector<Vec2> centres;
    for (const auto& q : s.samples) centres.push_back(q.position);
    doc.polyline(to_px(a, centres), SvgStyle{color, 0.6, "none", "", "path"});
    for (const auto& q : s.samples) {
      doc.circle(a.px(q.position.x()), a.py(q.position.y()), std::max(s.radius * scale, 1.0),
                 SvgStyle{color, 0.8, "none", "", cls});
    }
  }
  for (const auto& g : p.goals) {
    const double gx = a.px(g.x()), gy = a.py(g.y());
    doc.begin_group("goal");
    doc.line(gx - 5, gy - 5, gx + 5, gy + 5, SvgStyle{"#1a9850", 2.0, "none", "", ""});
    doc.line(gx - 5, gy + 5, gx + 5, gy - 5, SvgStyle{"#1a9850", 2.0, "none", "", ""});
    doc.end_group();
  }
  // Legend: one entry per series label kind, in order.
  double ly = oy + kPanelH - 12;
  double lx = ox + 60;
  for (const auto& s : p.series) {
    const char* color = s.is_robot ? kRobotColor : kObstacleColor;
    doc.circle(lx + 5, ly - 4, 5, SvgStyle{color, 1.0, "none", "", "legend"});
    doc.text(lx + 14, ly, s.label, 11);
    lx += 24 + 7.0 * static_cast<double>(s.label.size());
  }
}

void draw_motion_panel(SvgDocument& doc, const MotionPanel& p, double ox, double oy) {
  doc.text(ox + kPanelW / 2, oy + 18, p.title, 13, "middle");
  Range t;
  for (const auto& s : p.samples) t.add(s.t);
  const Range tr = t.empty() ? Range{0.0, 1.0} : (t.hi > t.lo ? t : Range{t.lo, t.lo + 1.0});
  struct Row {
    const char* name;
    const char* label;
    double MotionSample::*field;
    const char* color;
  };
  const Row rows[] = {{"v", "v [m/s]", &MotionSample::v, "#1f4fd0"},
                      {"omega", "ω [rad/s]", &MotionSample::omega, "#d02020"},
                      {"theta", "θ [rad]", &MotionSample::theta, "#1a9850"}};
  const double top = oy + 30, plot_h = 86, gap = 14;
  for (int k = 0; k < 3; ++k) {
    const Row& row = rows[k];
    Range y;
    for (const auto& s : p.samples) y.add(s.*row.field);
    const Axes a{ox + 70, top + k * (plot_h + gap), kPanelW - 90, plot_h, tr, y.padded(0.08)};
    draw_axes(doc, a, "t [s]", row.label, k == 2);
    std::vector<std::pair<double, double>> pts;
    for (const auto& s : p.samples) {
      if (std::isfinite(s.t) && std::isfinite(s.*row.field)) {
        pts.emplace_back(a.px(s.t), a.py(s.*row.field));
      }
    }
    doc.polyline(pts, SvgStyle{row.color, 1.2, "none", "", std::string("curve ") + row.name});
  }
}

}  // namespace

std::string trajectory_svg(const std::vector<TrajectoryPanel>& panels, int columns) {
  const int cols = std::max(1, std::min<int>(columns, std::max<int>(1, panels.size())));
  const int rows = std::max(1, static_cast<int>((panels.size() + cols - 1) / cols));
  SvgDocument doc(cols * kPanelW, rows * kPanelH);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    doc.begin_group("panel");
    draw_trajectory_panel(doc, panels[i], static_cast<double>(i % cols) * kPanelW,
                          static_cast<double>(i / cols) * kPanelH);
    doc.end_group();
  }
  return doc.str();
}

std::string motion_svg(const std::vector<MotionPanel>& panels, int columns) {
  const int cols = std::max(1, std::min<int>(columns, std::max<int>(1, panels.size())));
  const int rows = std::max(1, static_cast<int>((panels.size() + cols - 1) / cols));
  SvgDocument doc(cols * kPanelW, rows * kPanelH);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    doc.begin_group("panel");
    draw_motion_panel(doc, panels[i], static_cast<double>(i % cols) * kPanelW,
                      static_cast<double>(i / cols) * kPanelH);
    doc.end_group();
  }
  return doc.str();
}

std::string success_rate_svg(const SuccessRateFigure& fig) {
  constexpr double kW = 780, kH = 440;
  SvgDocument doc(kW, kH);
  doc.text(kW / 2, 22, fig.title, 14, "middle");
  Range x;
  for (const auto& s : fig.series)
    for (const auto& p : s.points) x.add(p.speed);
  const Range xr = x.empty() ? Range{0.0, 1.0}
                             : Range{x.lo - fig.x_pad - 0.02 * (x.hi - x.lo),
                                     x.hi + fig.x_pad + 0.02 * (x.hi - x.lo)};
  const Axes a{70, 40, kW - 320, kH - 100, xr, Range{0.0, 100.0}};
  draw_axes(doc, a, fig.x_label, "success rate [%]", true, fig.x_categories);
  const std::size_t n = fig.series.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = fig.series[i];
    const char* color = kSeriesColors[i % std::size(kSeriesColors)];
    const double dodge = (static_cast<double>(i) - 0.5 * static_cast<double>(n - 1)) * fig.dodge;
    std::vector<std::pair<double, double>> line;
    long succ = 0, trials = 0;
    for (const auto& p : s.points) {
      if (p.trials <= 0) continue;
      const double rate = 100.0 * static_cast<double>(p.successes) / static_cast<double>(p.trials);
      const double px = a.px(p.speed + dodge);
      line.emplace_back(px, a.py(rate));
      succ += p.successes;
      trials += p.trials;
    }
    doc.begin_group("method");
    doc.polyline(line, SvgStyle{color, 1.8, "none", "", "series"});
    for (const auto& p : s.points) {
      if (p.trials <= 0) continue;
      const double rate = 100.0 * static_cast<double>(p.successes) / static_cast<double>(p.trials);
      const double px = a.px(p.speed + dodge);
      const double lo = a.py(100.0 * std::clamp(p.lo, 0.0, 1.0));
      const double hi = a.py(100.0 * std::clamp(p.hi, 0.0, 1.0));
      const SvgStyle bar{color, 1.2, "none", "", ""};
      doc.begin_group("errorbar");
      doc.line(px, lo, px, hi, bar);
      doc.line(px - 4, lo, px + 4, lo, bar);
      doc.line(px - 4, hi, px + 4, hi, bar);
      doc.end_group();
      doc.circle(px, a.py(rate), 3.5, SvgStyle{color, 1.0, color, "", "marker"});
    }
    doc.end_group();
    // Legend with the pooled rate over the sweep.
    const double ly = 60 + 22.0 * static_cast<double>(i);
    const double lx = a.left + a.width + 20;
    doc.line(lx, ly - 4, lx + 22, ly - 4, SvgStyle{color, 1.8, "none", "", "legend"});
    doc.circle(lx + 11, ly - 4, 3.5, SvgStyle{color, 1.0, color, "", "legend"});
    std::string label = s.method;
    if (trials > 0) {
      label += " (" + svg_number(100.0 * static_cast<double>(succ) / trials, 1) + " %, n=" +
               std::to_string(trials) + ")";
    }
    doc.text(lx + 28, ly, label, 12);
  }
  return doc.str();
}

std::string heat_color(double rate) {
  // ColorBrewer RdYlGn end and middle stops, interpolated linearly in RGB.
  constexpr int kStops[3][3] = {{0xd7, 0x30, 0x27}, {0xfe, 0xe0, 0x8b}, {0x1a, 0x98, 0x50}};
  const double t = std::clamp(std::isfinite(rate) ? rate : 0.0, 0.0, 1.0) * 2.0;
  const int k = t >= 1.0 ? 1 : 0;
  const double f = t - k;
  char buf[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<int>(std::lround(kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

std::string heatmap_svg(const HeatMapFigure& fig) {
  constexpr double kCellW = 76, kCellH = 44, kLeft = 110, kTop = 64, kGap = 40, kBottom = 70;
  const double cols = static_cast<double>(fig.x_values.size()), rows = static_cast<double>(fig.y_values.size());
  const double panel_w = kLeft + cols * kCellW;
  const double width = std::max(420.0, static_cast<double>(fig.panels.size()) * (panel_w + kGap) + kGap);
  SvgDocument doc(width, kTop + rows * kCellH + kBottom);
  doc.text(width / 2, 22, fig.title, 14, "middle");
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const HeatPanel& panel = fig.panels[p];
    const double ox = kGap + static_cast<double>(p) * (panel_w + kGap) + kLeft;
    doc.begin_group("panel");
    doc.text(ox + cols * kCellW / 2, kTop - 14, panel.title, 13, "middle");
    for (std::size_t r = 0; r < fig.y_values.size(); ++r) {
      // Row 0 at the bottom, as on a plot's y axis.
      const double y = kTop + (rows - 1.0 - static_cast<double>(r)) * kCellH;
      doc.text(ox - 8, y + kCellH / 2 + 4, fig.y_values[r], 11, "end");
      for (std::size_t c = 0; c < fig.x_values.size(); ++c) {
        const HeatCell cell = r < panel.cells.size() && c < panel.cells[r].size() ? panel.cells[r][c] : HeatCell{};
        const double x = ox + static_cast<double>(c) * kCellW;
        const double rate = cell.trials > 0 ? static_cast<double>(cell.successes) / static_cast<double>(cell.trials) : NAN;
        doc.rect(x, y, kCellW, kCellH, SvgStyle{"white", 1.0, cell.trials > 0 ? heat_color(rate) : "#eeeeee", "", "cell"});
        doc.text(x + kCellW / 2, y + kCellH / 2 - 1, cell.trials > 0 ? svg_number(100.0 * rate, 0) + " %" : "-", 12, "middle");
        doc.text(x + kCellW / 2, y + kCellH / 2 + 13, "n=" + std::to_string(cell.trials), 9, "middle");
      }
    }
    for (std::size_t c = 0; c < fig.x_values.size(); ++c)
      doc.text(ox + (static_cast<double>(c) + 0.5) * kCellW, kTop + rows * kCellH + 16, fig.x_values[c], 11, "middle");
    doc.text(ox + cols * kCellW / 2, kTop + rows * kCellH + 36, fig.x_label, 12, "middle");
    doc.text(ox - kLeft + 20, kTop + rows * kCellH / 2, fig.y_label, 12, "middle", -90.0);
    doc.end_group();
  }
  return doc.str();
}

void write_svg(const std::filesystem::path& file, const std::string& svg) {
  if (file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
  }
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  out << svg;
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace sidestep::render
