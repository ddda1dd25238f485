// World agents: where scripted, profiled and social_force movers are at each instant, and
// how their kinematic bodies are driven there tick by tick.
#include <algorithm>
#include <cmath>

#include "sim/geometry.hpp"
#include "sim/motion.hpp"
#include "sim/world_internal.hpp"

namespace sidestep::sim {

namespace {

/// A profiled or social agent's pose; `walked` drives the gait, `direction` its facing.
void place_legs(const World::Agent& a, double walked, AgentPose& out) {
  if (a.person == nullptr || a.person->model != PersonModel::legs) return;
  const LegPositions legs =
      leg_positions(out.center, out.direction, walked, a.route.speed, a.person->step_time, a.person->leg_spacing);
  out.legs[0] = legs.left;
  out.legs[1] = legs.right;
}

AgentPose evaluate_social(const World::Agent& a) {
  AgentPose out;
  out.center = a.social->position;
  out.direction = a.social->heading;
  out.velocity = a.social->velocity;
  place_legs(a, a.social->walked, out);
  return out;
}

/// A non-constant profile: the route point `along`, shifted `lateral` across the segment.
AgentPose evaluate_profiled(const World::Agent& a, double t) {
  AgentPose out;
  const double tau = t > a.start_time ? std::min(t - a.start_time, a.finish_tau) : 0.0;
  const ProfilePoint pp = a.profile->at(tau);
  const RoutePoint rp = a.route_table.at(pp.along);
  const Vec2 normal(-rp.direction.y(), rp.direction.x());
  out.center = rp.position + pp.lateral * normal;
  const bool moving = t >= a.start_time && tau < a.finish_tau && a.route.points.size() > 1;
  if (moving) out.velocity = pp.along_rate * rp.direction + pp.lateral_rate * normal;
  const double speed = out.velocity.norm();
  out.direction = speed > 1e-9 ? Vec2(out.velocity / speed) : rp.direction;
  if (a.route.points.size() == 1 && a.person != nullptr)
    out.direction = Vec2(std::cos(a.person->heading), std::sin(a.person->heading));
  place_legs(a, pp.along, out);
  return out;
}

}  // namespace

AgentPose evaluate_agent(const World::Agent& a, double t) {
  if (a.social) return evaluate_social(a);
  if (a.profile) return evaluate_profiled(a, t);
  AgentPose out;
  const double walked = t > a.start_time ? a.route.speed * (t - a.start_time) : 0.0;
  const RoutePoint rp = a.route_table.at(walked);
  out.center = rp.position;
  out.direction = rp.direction;
  if (a.route.points.size() == 1 && a.person != nullptr)
    out.direction = Vec2(std::cos(a.person->heading), std::sin(a.person->heading));
  const bool moving = t >= a.start_time && !rp.finished && a.route.points.size() > 1;
  out.velocity = moving ? Vec2(a.route.speed * rp.direction) : Vec2(Vec2::Zero());
  place_legs(a, rp.walked, out);  // a person at the end of a `stop` route stands still
  return out;
}

void World::prepare_agent_motion(Agent& a) {
  a.route_table = RouteTable(a.route.points, a.route.at_end);
  const MotionSpec& m = a.route.motion;
  if (m.speed_jitter > 0.0)
    a.route.speed = std::max(0.0, a.route.speed + std::uniform_real_distribution<double>(-m.speed_jitter, m.speed_jitter)(rng_));
  if (a.person != nullptr) {
    PersonSpec walking = *a.person;
    walking.route.speed = a.route.speed;
    a.extent = person_extent(walking);
  } else {
    a.extent = a.obstacle->shape == ObstacleShape::cylinder ? a.obstacle->radius : 0.5 * a.obstacle->size.norm();
  }
  if (a.person != nullptr && a.person->behaviour == PersonBehaviour::social_force) {
    SocialState st;
    st.position = a.route.points.front();
    st.target = a.route.points.size() > 1 ? 1 : 0;
    st.heading = a.route.points.size() > 1 ? Vec2((a.route.points[1] - a.route.points[0]).normalized())
                                           : Vec2(std::cos(a.person->heading), std::sin(a.person->heading));
    a.social = st;
    return;
  }
  if (m.profile == MotionProfile::constant) return;
  a.profile.emplace(m, a.route.speed, scenario_.time_limit_s, rng_);
  if (a.route.at_end == PathEnd::stop && a.route.points.size() > 1)
    a.finish_tau = a.profile->time_to_walk(polyline_length(a.route.points));
}

void World::drive_agents_to(double t_next) {
  const Vec2 robot_pos = from_b2(robot_->GetPosition());
  for (auto& ap : agents_) {
    Agent& a = *ap;
    if (a.waiting_for_trigger && (robot_pos - a.route.points.front()).norm() <= a.route.trigger_distance) {
      a.waiting_for_trigger = false;
      a.start_time = time_s() + a.route.start_delay_s;
    }
  }
  step_social_agents(t_next);
  for (auto& ap : agents_) {
    Agent& a = *ap;
    const AgentPose next = evaluate_agent(a, t_next);
    for (std::size_t k = 0; k < a.bodies.size(); ++k) {
      const Vec2 target = a.bodies.size() == 2 ? next.legs[k] : next.center;
      const b2Vec2 v = to_b2((target - body_position(a, k)) / dt_);
      if (a.discs[k] >= 0) far_discs_->set_velocity(a.discs[k], v);
      else a.bodies[k]->SetLinearVelocity(v);
    }
  }
}

void World::step_social_agents(double t_next) {
  if (std::none_of(agents_.begin(), agents_.end(), [](const auto& a) { return a->social.has_value(); })) return;
  const double t = time_s();
  std::vector<SocialBody> bodies;  // every agent now, before any social step
  for (const auto& ap : agents_) {
    const AgentPose pose = evaluate_agent(*ap, t);
    bodies.push_back({pose.center, pose.velocity, ap->extent});
  }
  const SocialForceSpec& sf = scenario_.social_force;
  const SocialBody robot{from_b2(robot_->GetPosition()), from_b2(robot_->GetLinearVelocity()), scenario_.robot.radius};
  std::vector<Vec2> accelerations(agents_.size(), Vec2::Zero());
  std::vector<SocialBody> others;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const Agent& a = *agents_[i];
    if (!a.social || !(t_next > a.start_time)) continue;
    const SocialState& st = *a.social;
    others.clear();
    for (std::size_t j = 0; j < agents_.size(); ++j)
      if (j != i) others.push_back(bodies[j]);
    SocialAgentInput in;
    in.self = bodies[i];
    const Vec2 to_goal = a.route.points[st.target] - st.position;
    const bool last = st.target + 1 == a.route.points.size() && a.route.at_end == PathEnd::stop;
    if (!(last && to_goal.norm() <= sf.waypoint_radius) && to_goal.norm() > 0.0) in.goal_direction = to_goal.normalized();
    in.desired_speed = a.route.speed;
    in.robot_awareness = a.person->robot_awareness;
    accelerations[i] = social_acceleration(sf, in, others, robot, social_geometry_);
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = *agents_[i];
    if (!a.social || !(t_next > a.start_time)) continue;
    SocialState& st = *a.social;
    st.velocity = integrate_velocity(st.velocity, accelerations[i], dt_, sf.max_speed_ratio * a.route.speed);
    st.position += st.velocity * dt_;
    const double speed = st.velocity.norm();
    st.walked += speed * dt_;
    constexpr double kFacingSpeed = 0.05;  // [m/s] ours: slower, the person keeps facing where it faced
    if (speed > kFacingSpeed) st.heading = st.velocity / speed;
    const std::size_t n = a.route.points.size();
    if ((a.route.points[st.target] - st.position).norm() <= sf.waypoint_radius && (st.target + 1 < n || a.route.at_end == PathEnd::loop))
      st.target = (st.target + 1) % n;
  }
}

}  // namespace sidestep::sim
