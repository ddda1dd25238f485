#include "sim/social_force.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::sim {

namespace {

Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

Vec2 left_normal(const Vec2& v) { return Vec2(-v.y(), v.x()); }

}  // namespace

void StaticGeometry::add_polygon(const std::vector<Vec2>& corners) {
  for (std::size_t i = 0; i < corners.size(); ++i) segments.emplace_back(corners[i], corners[(i + 1) % corners.size()]);
}

std::optional<Vec2> closest_obstacle_point(const StaticGeometry& geometry, const Vec2& p) {
  std::optional<Vec2> best;
  double best_d2 = 0.0;
  auto consider = [&](const Vec2& q) {
    const double d2 = (q - p).squaredNorm();
    if (!best || d2 < best_d2) best = q, best_d2 = d2;
  };
  for (const auto& [a, b] : geometry.segments) consider(closest_on_segment(p, a, b));
  for (const auto& c : geometry.discs) {
    const Vec2 out = p - c.center;
    const double n = out.norm();
    consider(n > 0.0 ? Vec2(c.center + c.radius * out / n) : Vec2(c.center + Vec2(c.radius, 0.0)));
  }
  return best;
}

Vec2 desired_force(const SocialForceSpec& p, const Vec2& velocity, const Vec2& direction, double desired_speed) {
  return (desired_speed * direction - velocity) / p.relaxation_time;
}

Vec2 obstacle_force(const SocialForceSpec& p, const Vec2& position, const Vec2& nearest, double radius) {
  const Vec2 away = position - nearest;
  const double d = away.norm();
  if (!(d > 0.0)) return Vec2::Zero();
  return std::exp(-(d - radius) / p.force_sigma_obstacle) * away / d;
}

Vec2 interaction_force(const SocialForceSpec& p, const SocialBody& self, const SocialBody& other) {
  const Vec2 diff = other.position - self.position;
  const double centres = diff.norm();
  if (!(centres > 0.0) || centres > p.neighbourhood_range) return Vec2::Zero();
  const Vec2 e = diff / centres;
  const double gap = centres - self.radius - other.radius;
  const double d = gap > 0.0 ? gap : 0.01;  // overlapping: pedsim's near-zero gap
  const Vec2 interaction = p.lambda_importance * (self.velocity - other.velocity) + e;
  const double length = interaction.norm();
  if (!(length > 0.0)) return Vec2::Zero();
  const Vec2 t = interaction / length;
  const double theta = std::atan2(t.x() * e.y() - t.y() * e.x(), t.dot(e));  // from t to e, > 0: other to the left
  const double b = p.gamma * length;
  const double side = theta >= 0.0 ? 1.0 : -1.0;  // head-on (0) steps right, as for an other on the left
  const double braking = -std::exp(-d / b - std::pow(p.n_prime * b * theta, 2));
  const double sideways = -side * std::exp(-d / b - std::pow(p.n * b * theta, 2));
  return braking * t + sideways * left_normal(t);
}

Vec2 social_acceleration(const SocialForceSpec& p, const SocialAgentInput& agent, const std::vector<SocialBody>& others,
                         const std::optional<SocialBody>& robot, const StaticGeometry& geometry) {
  Vec2 a = p.force_factor_desired * desired_force(p, agent.self.velocity, agent.goal_direction, agent.desired_speed);
  if (const auto nearest = closest_obstacle_point(geometry, agent.self.position))
    a += p.force_factor_obstacle * obstacle_force(p, agent.self.position, *nearest, agent.self.radius);
  for (const SocialBody& o : others) a += p.force_factor_social * interaction_force(p, agent.self, o);
  if (robot) a += p.force_factor_robot * agent.robot_awareness * interaction_force(p, agent.self, *robot);
  return a;
}

Vec2 integrate_velocity(const Vec2& velocity, const Vec2& acceleration, double dt, double max_speed) {
  Vec2 v = velocity + acceleration * dt;
  const double speed = v.norm();
  if (speed > max_speed) v *= max_speed / speed;
  return v;
}

}  // namespace sidestep::sim
