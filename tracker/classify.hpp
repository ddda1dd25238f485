#pragma once
/// Section III-A-3: lines and circles. Algorithm 1 (split into subsets), Algorithm 2
/// (convexity against T_io) and the circle centre and radius.
#include <span>
#include <vector>

#include "tracker/isa.hpp"
#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// The result of classifying blocks: line segments and the blocks that become circles.
struct Classification {
  std::vector<Segment> segments;     ///< sensor frame
  std::vector<Block> circle_blocks;  ///< sensor frame
};

/// Algorithm 1: a block with >= T_N points whose farthest point from the chord p-q is
/// D_max <= split_ratio |S| becomes the line p-q; otherwise it is split at that point
/// (which both halves keep) and each half is classified again. Blocks (and halves) with
/// fewer than T_N points become circle blocks; with CircleRule::point_count_or_chord so do
/// blocks whose chord is shorter than max_circle_chord.
Classification split_and_classify(const std::vector<Block>& blocks, const TrackerParams::Classification& p);

/// split_and_classify in the compact form (the pipeline's path; split_and_classify calls
/// it): circle_runs index into blocks.points and carry their parent block's beams.
struct RunClassification {
  std::vector<Segment> segments;      ///< sensor frame
  std::vector<PointRun> circle_runs;  ///< into the classified PointRuns::points
};
RunClassification classify_runs(const PointRuns& blocks, const TrackerParams::Classification& p);
/// classify_runs into `out` (its storage reused), the distance loop built for `isa` (one
/// cpu_supports; every Isa gives the same bits).
void classify_runs(const PointRuns& blocks, const TrackerParams::Classification& p, RunClassification& out,
                   Isa isa = fastest_isa());

/// Algorithm 2: point p_i is inside the triangle (o_l, p_1, p_N) when the cross products
/// T1 = p_i o_l x p_i p_1, T2 = p_i p_1 x p_i p_N, T3 = p_i p_N x p_i o_l share one strict
/// sign. Convex (true) when N_inside > T_io * N_outside and N_inside > 0 (this is
/// r_io = N_i / N_o > T_io without dividing by zero). The end points are not tested.
bool is_convex(std::span<const ScanPoint> points, const Vec2& lidar_origin, double t_io);

/// The paper's circle: centre = midpoint of the chord p_1 p_N, true_radius = distance to
/// the farthest point; radius = true_radius + safety_margin. Sensor frame, origin = lidar.
Circle circle_chord_midpoint(std::span<const ScanPoint> points, const TrackerParams::Classification& p);
inline Circle circle_chord_midpoint(const Block& b, const TrackerParams::Classification& p) {
  return circle_chord_midpoint(std::span<const ScanPoint>(b.points), p);
}

/// Least-squares (Kasa) circle fit: minimises sum (x^2 + y^2 + D x + E y + F)^2. Falls back
/// to circle_chord_midpoint with fewer than 3 points, a singular system, a radius above
/// max_fit_radius, or a centre nearer the lidar than the nearest return.
Circle circle_least_squares(std::span<const ScanPoint> points, const TrackerParams::Classification& p);
inline Circle circle_least_squares(const Block& b, const TrackerParams::Classification& p) {
  return circle_least_squares(std::span<const ScanPoint>(b.points), p);
}

/// Ours (not in the paper): greedily merges circles (any frame) whose centres are closer than
/// circle_merge_distance, in order. The merged centre is the point-count-weighted mean; its
/// true_radius encloses both circles; convex is the larger one's. A background circle never
/// merges with a non-background one (a person next to a wall stays a person).
std::vector<Circle> merge_close_circles(std::vector<Circle> circles, const TrackerParams::Classification& p);

/// Dispatches on p.circle_variant.
Circle circle_from_points(std::span<const ScanPoint> points, const TrackerParams::Classification& p);
inline Circle circle_from_block(const Block& b, const TrackerParams::Classification& p) {
  return circle_from_points(std::span<const ScanPoint>(b.points), p);
}

}  // namespace sidestep::tracker
