#pragma once
/// The "half model-free" part (III-B): detections on the known static map are background,
/// not new tracks.
#include <vector>

#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// True when an occupied cell lies within `tolerance` of world point q (distance from q to
/// the cell's square). Cells outside the map are unknown, never background.
bool on_background(const OccupancyGrid& map, const Vec2& q, double tolerance);

/// A block (its points already in the WORLD frame) is background when at least
/// min_fraction of its points are on_background. An empty map holds no background.
bool is_background(const OccupancyGrid& map, const std::vector<Vec2>& world_points,
                   const TrackerParams::Background& p);

}  // namespace sidestep::tracker
