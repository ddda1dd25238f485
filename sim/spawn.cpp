// New static obstacles that are NOT in the known map, placed by rejection sampling.
#include <cmath>
#include <numbers>

#include "sim/geometry.hpp"
#include "core/input_error.hpp"
#include "sim/motion.hpp"
#include "sim/world_internal.hpp"

namespace sidestep::sim {

// A candidate is kept when (with r its bounding radius, exact for circles, half the
// diagonal for boxes):
//  - its shape stays keep_clear from the (jittered) start and from every goal;
//  - its bounding disc keeps min_gap to the known map, to every earlier spawn and to every
//    agent's starting place.
// Since min_gap exceeds the robot's diameter, the spawned shapes never join each other or
// the walls into a barrier: the route stays passable (obstacles are islands in free space).
void World::spawn_random_obstacles() {
  const RandomizationSpec& rnd = scenario_.randomization;
  const Vec2 start(start_.x, start_.y);
  struct Placed { Vec2 c; double r; };
  std::vector<Placed> placed;
  std::vector<Placed> agents;
  for (const auto& o : scenario_.obstacles)
    agents.push_back({o.route.points.front(), o.shape == ObstacleShape::cylinder ? o.radius : 0.5 * o.size.norm()});
  for (const auto& p : scenario_.people) agents.push_back({p.route.points.front(), person_extent(p)});

  b2BodyDef def;
  b2Body* body = world_->CreateBody(&def);
  for (std::size_t ri = 0; ri < rnd.spawn.size(); ++ri) {
    const SpawnRegionSpec& region = rnd.spawn[ri];
    std::uniform_real_distribution<double> ux(region.min.x(), region.max.x());
    std::uniform_real_distribution<double> uy(region.min.y(), region.max.y());
    std::uniform_real_distribution<double> radius(region.radius_range.x(), region.radius_range.y());
    std::uniform_real_distribution<double> side(region.side_range.x(), region.side_range.y());
    std::uniform_real_distribution<double> angle(0.0, std::numbers::pi);
    for (int k = 0; k < region.count; ++k) {
      bool done = false;
      for (int attempt = 0; attempt < rnd.max_attempts && !done; ++attempt) {
        const bool circle = unit_uniform_(rng_) < region.circle_fraction;
        const Vec2 c(ux(rng_), uy(rng_));
        CircleShape disc{c, 0.0};
        BoxShape box{c, Vec2::Ones(), 0.0};
        double r = 0.0;
        if (circle) {
          disc.radius = radius(rng_);
          r = disc.radius;
        } else {
          box.size = Vec2(side(rng_), side(rng_));
          box.angle = angle(rng_);
          r = 0.5 * box.size.norm();
        }
        auto shape_distance = [&](const Vec2& p) {
          return circle ? distance_to_disc(p, disc.center, disc.radius) : distance_to_convex_polygon(p, box.corners());
        };
        bool ok = shape_distance(start) >= rnd.keep_clear + scenario_.robot.radius;
        for (const auto& g : scenario_.goals.points) ok = ok && shape_distance(g) >= rnd.keep_clear;
        ok = ok && distance_to_map(c, scenario_.map) - r >= rnd.min_gap;
        for (const auto& q : placed) ok = ok && (q.c - c).norm() - q.r - r >= rnd.min_gap;
        for (const auto& q : agents) ok = ok && (q.c - c).norm() - q.r - r >= rnd.min_gap;
        if (!ok) continue;
        done = true;
        placed.push_back({c, r});
        fixture_names_.push_back("spawned " + std::to_string(placed.size() - 1) + " (" + region.name + ")");
        b2FixtureDef f;
        f.userData.pointer = fixture_names_.size();
        f.friction = 0.0f;
        b2CircleShape cs;
        b2PolygonShape ps;
        if (circle) {
          cs.m_p = to_b2(c);
          cs.m_radius = static_cast<float>(disc.radius);
          f.shape = &cs;
          spawned_circles_.push_back(disc);
        } else {
          ps.SetAsBox(static_cast<float>(0.5 * box.size.x()), static_cast<float>(0.5 * box.size.y()), to_b2(c),
                      static_cast<float>(box.angle));
          f.shape = &ps;
          spawned_boxes_.push_back(box);
        }
        body->CreateFixture(&f);
      }
      if (!done)
        throw InputError(describe_input_error(
            scenario_.file.string(), 0, "randomization.spawn." + std::to_string(ri) + ".count",
            "could not place obstacle " + std::to_string(k + 1) + " of region '" + region.name + "' in " +
                std::to_string(rnd.max_attempts) + " attempts: region too small for count, sizes and min_gap",
            std::to_string(region.count)));
    }
  }
}

}  // namespace sidestep::sim
