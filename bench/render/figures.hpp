#pragma once
/// The paper's figures as SVG: Fig. 7 (footprints every 0.2 s), Fig. 8 (v, omega, theta
/// over time) and the headline success rate against obstacle speed with Wilson intervals.
///
/// Why SVG written by the program, and not gnuplot or a PNG plot: it needs no extra
/// dependency (gnuplot would be one more Debian package for every user and CI); the bytes
/// depend only on the data (fixed number formatting), so the same seed gives the same figure
/// and a figure's change shows up in `git diff`; GitHub and every browser display SVG
/// inline, so the README and results/summary.md can link the files directly; and the
/// figures are plain data -> shapes, small enough to test by counting their marks.
///
/// The inputs are plain data: `reproduce` fills them from its summaries and from trials it
/// records in memory (figure_inputs.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "planner/types.hpp"

namespace sidestep::render {

using planner::Vec2;

/// [s] Fig. 7 draws the robot's and the obstacle's footprints at this constant interval.
inline constexpr double kFootprintInterval = 0.2;

/// A position at a time.
struct TimedPoint {
  double t = 0.0;                ///< [s]
  Vec2 position = Vec2::Zero();  ///< [m]
};

/// One body's footprints (circles of `radius` at each sample).
struct FootprintSeries {
  std::string label;               ///< legend text, e.g. "robot", "obstacle 1"
  double radius = 0.0;             ///< [m] footprint radius
  bool is_robot = false;           ///< robot blue, obstacles red (Fig. 7)
  std::vector<TimedPoint> samples; ///< e.g. every kFootprintInterval
};

/// One Fig. 7 sub-plot.
struct TrajectoryPanel {
  std::string title;                            ///< e.g. "(a) proposed, 0.4 m/s"
  std::vector<std::vector<Vec2>> walls;         ///< [m] optional map polylines
  std::vector<FootprintSeries> series;
  std::vector<Vec2> goals;                      ///< [m]
};

/// The robot's motion at one instant (Fig. 8).
struct MotionSample {
  double t = 0.0;      ///< [s]
  double v = 0.0;      ///< [m/s] linear velocity
  double omega = 0.0;  ///< [rad/s] angular velocity
  double theta = 0.0;  ///< [rad] orientation
};

/// One Fig. 8 sub-plot: v, omega and theta against time, stacked.
struct MotionPanel {
  std::string title;
  std::vector<MotionSample> samples;
};

/// One method at one obstacle speed: the counts and the 95 % interval of the rate.
struct SpeedPoint {
  double speed = 0.0;   ///< [m/s] obstacle speed
  long successes = 0;
  long trials = 0;
  double lo = 0.0;      ///< [0, 1] lower bound of the success rate (Wilson 95 %)
  double hi = 1.0;      ///< [0, 1] upper bound
};

/// One method's success rate over the speed sweep.
struct SpeedSeries {
  std::string method;             ///< legend text, e.g. "tracker" or "baseline"
  std::vector<SpeedPoint> points; ///< in plotting order (ascending speed)
};

/// The headline figure of `reproduce`, and a grid's success against one axis (`speed` is
/// then that axis' value, or a category index).
struct SuccessRateFigure {
  std::string title = "Success rate against obstacle speed (95 % Wilson intervals)";
  std::string x_label = "obstacle speed [m/s]";
  std::vector<SpeedSeries> series;
  std::vector<std::string> x_categories;  ///< non-empty: x is an index into these tick labels
  double dodge = 0.012;                   ///< [x units] sideways offset between series
  double x_pad = 0.05;                    ///< [x units] margin beyond the data on each side
};

/// One cell of a heat map: a success count out of trials.
struct HeatCell {
  long successes = 0;
  long trials = 0;
};

/// One method's heat map: cells[row][column], rows the y values, columns the x values.
struct HeatPanel {
  std::string title;
  std::vector<std::vector<HeatCell>> cells;
};

/// Success rate over two axes, one panel per method side by side on one colour scale.
struct HeatMapFigure {
  std::string title;
  std::string x_label, y_label;
  std::vector<std::string> x_values, y_values;  ///< column and row tick labels
  std::vector<HeatPanel> panels;
};

/// Fig. 7: the panels in a grid of `columns`, each at equal x/y scale. Marks carry
/// class="footprint robot" / "footprint obstacle", goals class="goal".
std::string trajectory_svg(const std::vector<TrajectoryPanel>& panels, int columns = 3);

/// Fig. 8: each panel stacks v [m/s], omega [rad/s] and theta [rad] over t [s]; curves carry
/// class="curve v" / "curve omega" / "curve theta".
std::string motion_svg(const std::vector<MotionPanel>& panels, int columns = 3);

/// Success rate [%] against obstacle speed, one polyline per series (class="series"), one
/// marker (class="marker") and one error bar group (class="errorbar") per point with
/// trials > 0; overlapping bars are dodged sideways by a few hundredths of a m/s.
std::string success_rate_svg(const SuccessRateFigure& figure);

/// Heat maps: per panel one rect (class="cell") per cell, coloured red (0 %) through yellow
/// to green (100 %), grey without trials, labelled with the rate and n.
std::string heatmap_svg(const HeatMapFigure& figure);

/// The heat map colour of a success rate in [0, 1]: "#rrggbb".
std::string heat_color(double rate);

/// Writes `svg` to `file` (parent directories are created). Throws std::runtime_error
/// naming the file on failure.
void write_svg(const std::filesystem::path& file, const std::string& svg);

}  // namespace sidestep::render
