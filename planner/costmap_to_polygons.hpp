#pragma once
/// Baseline perception, stage 2: costmap_converter's CostmapToPolygonsDBSMCCH.
/// DBSCAN on the lethal cells' centres (eps = cluster_max_distance, a point is a core
/// point with >= cluster_min_pts neighbours other than itself, a cluster stops growing at
/// cluster_max_pts), then a monotone-chain convex hull per cluster, simplified by
/// Douglas-Peucker with convex_hull_min_pt_separation. Noise cells become single points.
/// Output polygons are CCW; 1 vertex = point, 2 = line. All static (no velocity).
#include <vector>

#include "planner/params.hpp"
#include "planner/rolling_costmap.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// DBSCAN clusters of `points` (indices); clusters[0] holds the noise points.
std::vector<std::vector<int>> dbscan_clusters(const std::vector<Vec2>& points, const ConverterParams& params);

/// Convex hull (monotone chain, CCW, collinear points dropped), then simplified.
std::vector<Vec2> convex_hull(std::vector<Vec2> points, double min_pt_separation);

/// The converter on arbitrary cell centres (the costmap's lethal cells).
std::vector<PolygonObstacle> points_to_polygons(const std::vector<Vec2>& points, const ConverterParams& params);

/// The converter on a costmap.
std::vector<PolygonObstacle> costmap_to_polygons(const RollingCostmap& costmap, const ConverterParams& params);

}  // namespace sidestep::planner
