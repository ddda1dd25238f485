#pragma once
/// Scripted kinematics of moving obstacles and people: where a route puts its agent after
/// walking a distance s, and where a walking person's two legs are. Pure functions of s,
/// so the world can set kinematic-body velocities that land exactly on the next tick's pose.
#include <vector>

#include "sim/scenario.hpp"

namespace sidestep::sim {

/// Position and unit travel direction after walking arc length s along a route's points.
/// `loop` closes the route back to its first point and repeats; `stop` clamps at the end.
struct RoutePoint {
  Vec2 position = Vec2::Zero();   ///< [m]
  Vec2 direction = Vec2(1, 0);    ///< unit tangent (the last segment's after the end)
  bool finished = false;          ///< `stop` route past its end
  double walked = 0.0;            ///< [m] s, held at the route's length once a `stop` route is finished
};
RoutePoint route_point(const std::vector<Vec2>& points, PathEnd at_end, double s);

/// A route's segments measured once: at(s) equals route_point(points, at_end, s) bit for
/// bit (the same expressions on the same inputs), without re-measuring every segment.
class RouteTable {
 public:
  RouteTable() = default;
  RouteTable(const std::vector<Vec2>& points, PathEnd at_end);
  RoutePoint at(double s) const;

 private:
  struct Segment {
    Vec2 start = Vec2::Zero(), delta = Vec2::Zero(), direction = Vec2(1, 0);  ///< point k, to point k+1, unit
    double length = 0.0;           ///< [m]
  };
  Vec2 first_ = Vec2::Zero();
  PathEnd at_end_ = PathEnd::stop;
  bool single_ = true;  ///< fewer than two points: always at the first
  std::vector<Segment> segments_;
  double total_ = 0.0;
};

/// The two leg centres of a person at body position c facing `direction` after walking s.
/// Gait: the step length is L = speed * step_time; each leg alternates between stance
/// (fixed on the ground, body-frame offset going +L/2 -> -L/2) and swing (-L/2 -> +L/2),
/// one step per L walked, so the stride follows the walking speed. Legs sit
/// +-leg_spacing/2 to the side. A standing person (speed 0) has both legs side by side.
struct LegPositions {
  Vec2 left = Vec2::Zero();
  Vec2 right = Vec2::Zero();
};
LegPositions leg_positions(const Vec2& c, const Vec2& direction, double s, double speed, double step_time,
                           double leg_spacing);

/// [m] radius of the disc around the body centre that always holds both legs.
double person_extent(const PersonSpec& p);

}  // namespace sidestep::sim
