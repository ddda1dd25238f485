// World: building the Box2D bodies, stepping physics in lockstep, the robot and its sensors
// as the stack reads them (agents move in sim/agents.cpp).
#include <algorithm>
#include <cmath>

#include "sim/geometry.hpp"
#include "sim/motion.hpp"
#include "sim/world_internal.hpp"

namespace sidestep::sim {

const char* to_string(AgentKind k) {
  switch (k) {
    case AgentKind::person: return "person";
    case AgentKind::cylinder: return "cylinder";
    case AgentKind::box: return "box";
  }
  return "?";
}

const char* to_string(CollisionKind k) { return k == CollisionKind::passive ? "passive" : "active"; }

}  // namespace sidestep::sim

// Box2D 2.4 times every island of every step for b2World::GetProfile (seven gettimeofday
// calls per island: a hall of 200 kinematic legs spends half its physics there). Nothing
// reads the profile, so its timer is defined here as a no-op; the executable's definitions
// interpose on libbox2d's (its calls go through the PLT). Physics results do not change.
b2Timer::b2Timer() = default;
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace sidestep::sim {

/// Records the first fixture the robot touches (Box2D calls it inside Step).
class World::ContactLog : public b2ContactListener {
 public:
  explicit ContactLog(const b2Body* robot) : robot_(robot) {}
  void BeginContact(b2Contact* contact) override {
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    b2Fixture* other = a->GetBody() == robot_ ? b : (b->GetBody() == robot_ ? a : nullptr);
    if (other != nullptr && first_ == 0) first_ = other->GetUserData().pointer;
  }
  std::uintptr_t first() const { return first_; }  ///< fixture tag, 0 = none

 private:
  const b2Body* robot_;
  std::uintptr_t first_ = 0;
};

World::World(const Scenario& scenario, std::mt19937_64& rng)
    : scenario_(scenario),
      rng_(rng),
      localization_x_(scenario.robot.localization_error_sigma_xy, scenario.robot.localization_error_tau_s),
      localization_y_(scenario.robot.localization_error_sigma_xy, scenario.robot.localization_error_tau_s),
      localization_theta_(scenario.robot.localization_error_sigma_theta, scenario.robot.localization_error_tau_s) {
  dt_ = 1.0 / scenario_.physics.rate_hz;
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  far_discs_ = std::make_unique<FarDiscs>(*world_, scenario_.physics.far_movers_outside_box2d);

  // Random draws in a fixed order: start jitter, obstacle offsets, timing, spawns.
  const RandomizationSpec& rnd = scenario_.randomization;
  auto symmetric = [&](double half) { return half > 0.0 ? std::uniform_real_distribution<double>(-half, half)(rng_) : 0.0; };
  start_ = scenario_.robot.start;
  start_.x += symmetric(rnd.start_xy);
  start_.y += symmetric(rnd.start_xy);
  start_.theta += symmetric(rnd.start_theta);
  for (const auto& o : scenario_.obstacles) {
    RouteSpec route = o.route;
    const double lateral = symmetric(rnd.lateral_offset);
    if (route.points.size() >= 2) {
      const Vec2 d = (route.points[1] - route.points[0]).normalized();
      for (auto& p : route.points) p += lateral * Vec2(-d.y(), d.x());
    }
    obstacle_routes_.push_back(route);
  }
  std::vector<double> timing;
  for (std::size_t i = 0; i < scenario_.obstacles.size() + scenario_.people.size(); ++i)
    timing.push_back(rnd.timing_offset_s > 0.0 ? std::uniform_real_distribution<double>(0.0, rnd.timing_offset_s)(rng_) : 0.0);

  build_static();
  spawn_random_obstacles();
  build_agents();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = *agents_[i];
    a.route.start_delay_s += timing[i];
    a.waiting_for_trigger = a.route.trigger_distance > 0.0;
    if (!a.waiting_for_trigger) a.start_time = a.route.start_delay_s;
  }

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(Vec2(start_.x, start_.y));
  def.angle = static_cast<float>(start_.theta);
  def.allowSleep = false;
  robot_ = world_->CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(scenario_.robot.radius);
  b2FixtureDef fix;
  fix.shape = &disc;
  fix.density = 1.0f;
  fix.friction = 0.0f;
  fixture_names_.push_back("robot");
  fix.userData.pointer = fixture_names_.size();
  robot_->CreateFixture(&fix);
  contacts_ = std::make_unique<ContactLog>(robot_);
  world_->SetContactListener(contacts_.get());

  grid_ = rasterize_known_map(scenario_.map);
  prepare_lidar();
}

World::~World() = default;

void World::build_static() {
  b2BodyDef def;  // static, at the origin
  b2Body* ground = world_->CreateBody(&def);
  auto tag = [&](const std::string& name) {
    fixture_names_.push_back(name);
    b2FixtureDef f;
    f.userData.pointer = fixture_names_.size();
    f.friction = 0.0f;
    return f;
  };
  const MapSpec& map = scenario_.map;
  for (std::size_t i = 0; i < map.walls.size(); ++i) {
    for (std::size_t j = 0; j + 1 < map.walls[i].size(); ++j) {
      b2EdgeShape edge;
      edge.SetTwoSided(to_b2(map.walls[i][j]), to_b2(map.walls[i][j + 1]));
      b2FixtureDef f = tag("wall " + std::to_string(i));
      f.shape = &edge;
      ground->CreateFixture(&f);
    }
  }
  for (std::size_t i = 0; i < map.boxes.size(); ++i) {
    const BoxShape& b = map.boxes[i];
    b2PolygonShape poly;
    poly.SetAsBox(static_cast<float>(0.5 * b.size.x()), static_cast<float>(0.5 * b.size.y()), to_b2(b.center),
                  static_cast<float>(b.angle));
    b2FixtureDef f = tag("box " + std::to_string(i));
    f.shape = &poly;
    ground->CreateFixture(&f);
  }
  for (std::size_t i = 0; i < map.circles.size(); ++i) {
    b2CircleShape c;
    c.m_p = to_b2(map.circles[i].center);
    c.m_radius = static_cast<float>(map.circles[i].radius);
    b2FixtureDef f = tag("circle " + std::to_string(i));
    f.shape = &c;
    ground->CreateFixture(&f);
  }
}

void World::build_agents() {
  for (const auto& w : scenario_.map.walls)
    for (std::size_t j = 0; j + 1 < w.size(); ++j) social_geometry_.segments.emplace_back(w[j], w[j + 1]);
  for (const auto& b : scenario_.map.boxes) social_geometry_.add_polygon(b.corners());
  for (const auto& b : spawned_boxes_) social_geometry_.add_polygon(b.corners());
  social_geometry_.discs = scenario_.map.circles;
  social_geometry_.discs.insert(social_geometry_.discs.end(), spawned_circles_.begin(), spawned_circles_.end());

  auto make_body = [&](const Vec2& p, double angle, const b2Shape& shape, const std::string& name) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = to_b2(p);
    def.angle = static_cast<float>(angle);
    def.allowSleep = false;
    b2Body* body = world_->CreateBody(&def);
    fixture_names_.push_back(name);
    b2FixtureDef f;
    f.shape = &shape;
    f.friction = 0.0f;
    f.userData.pointer = fixture_names_.size();
    body->CreateFixture(&f);
    return body;
  };
  auto push_body = [&](Agent& a, b2Body* body) {
    a.bodies.push_back(body);
    a.discs.push_back(far_discs_->add(body));
  };
  std::int64_t id = 0;
  for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    const MovingObstacleSpec& o = scenario_.obstacles[i];
    auto a = std::make_unique<Agent>();
    a->id = id++;
    a->obstacle = &o;
    a->route = obstacle_routes_[i];
    prepare_agent_motion(*a);
    const AgentPose pose = evaluate_agent(*a, 0.0);
    const std::string name = "obstacle " + std::to_string(i);
    if (o.shape == ObstacleShape::cylinder) {
      a->kind = AgentKind::cylinder;
      b2CircleShape c;
      c.m_radius = static_cast<float>(o.radius);
      push_body(*a, make_body(pose.center, 0.0, c, name));
    } else {
      a->kind = AgentKind::box;
      // Along the route, not the profile's first velocity (a weaving box does not start askew).
      const Vec2 d = a->profile ? route_point(a->route.points, a->route.at_end, 0.0).direction : pose.direction;
      a->box_angle = std::atan2(d.y(), d.x());
      b2PolygonShape poly;
      poly.SetAsBox(static_cast<float>(0.5 * o.size.x()), static_cast<float>(0.5 * o.size.y()));
      push_body(*a, make_body(pose.center, a->box_angle, poly, name));
    }
    agents_.push_back(std::move(a));
  }
  for (std::size_t i = 0; i < scenario_.people.size(); ++i) {
    const PersonSpec& p = scenario_.people[i];
    auto a = std::make_unique<Agent>();
    a->id = id++;
    a->kind = AgentKind::person;
    a->person = &p;
    a->route = p.route;
    prepare_agent_motion(*a);
    const AgentPose pose = evaluate_agent(*a, 0.0);
    const std::string name = "person " + std::to_string(i);
    b2CircleShape c;
    if (p.model == PersonModel::legs) {
      c.m_radius = static_cast<float>(p.leg_radius);
      push_body(*a, make_body(pose.legs[0], 0.0, c, name));
      push_body(*a, make_body(pose.legs[1], 0.0, c, name));
    } else {
      c.m_radius = static_cast<float>(p.body_radius);
      push_body(*a, make_body(pose.center, 0.0, c, name));
    }
    agents_.push_back(std::move(a));
  }
}

void World::set_command(double v, double omega) {
  const RobotSpec& r = scenario_.robot;
  cmd_v_ = std::isfinite(v) ? std::clamp(v, -r.max_v, r.max_v) : 0.0;
  cmd_omega_ = std::isfinite(omega) ? std::clamp(omega, -r.max_omega, r.max_omega) : 0.0;
}

void World::drive_robot() {
  const RobotSpec& r = scenario_.robot;
  v_ += std::clamp(cmd_v_ - v_, -r.max_acc_v * dt_, r.max_acc_v * dt_);
  omega_ += std::clamp(cmd_omega_ - omega_, -r.max_acc_omega * dt_, r.max_acc_omega * dt_);
  // Midpoint heading: each tick is an exact chord of the arc of radius v / omega.
  const double heading = robot_->GetAngle() + 0.5 * omega_ * dt_;
  robot_->SetLinearVelocity(to_b2(Vec2(v_ * std::cos(heading), v_ * std::sin(heading))));
  robot_->SetAngularVelocity(static_cast<float>(omega_));
}

void World::step_physics_tick() {
  drive_robot();
  drive_agents_to(static_cast<double>(tick_ + 1) / scenario_.physics.rate_hz);
  far_discs_->before_step(*robot_, robot_->GetFixtureList()->GetShape()->m_radius, static_cast<float>(dt_));
  world_->Step(static_cast<float>(dt_), scenario_.physics.velocity_iterations, scenario_.physics.position_iterations);
  far_discs_->after_step(static_cast<float>(dt_));
  ++tick_;
  if (!collision_.happened && contacts_->first() != 0) {
    collision_.happened = true;
    collision_.with = fixture_names_[contacts_->first() - 1];
    collision_.tick = tick_;
    collision_.robot_speed = std::abs(v_);
    const bool mover = collision_.with.rfind("obstacle ", 0) == 0 || collision_.with.rfind("person ", 0) == 0;
    collision_.kind = mover && collision_.robot_speed <= kPassiveSpeed ? CollisionKind::passive : CollisionKind::active;
  }
}

void World::step_control_period() {
  const int n = scenario_.ticks_per_control();
  for (int i = 0; i < n; ++i) step_physics_tick();
}

double World::time_s() const { return static_cast<double>(tick_) / scenario_.physics.rate_hz; }  // exact for whole rates
double World::control_period() const { return 1.0 / scenario_.lidar.rate_hz; }

RobotTruth World::robot() const {
  RobotTruth t;
  const Vec2 p = from_b2(robot_->GetPosition());
  t.pose = {p.x(), p.y(), robot_->GetAngle()};
  const Vec2 vel = from_b2(robot_->GetLinearVelocity());
  // Speed along the heading (sign from the heading; the velocity points at the midpoint heading).
  const double along = vel.x() * std::cos(t.pose.theta) + vel.y() * std::sin(t.pose.theta);
  t.v = along < 0.0 ? -vel.norm() : vel.norm();
  t.omega = robot_->GetAngularVelocity();
  return t;
}

RobotTruth World::odometry() {
  RobotTruth t = robot();
  const RobotSpec& r = scenario_.robot;
  if (r.odometry_noise_v > 0.0) t.v += r.odometry_noise_v * unit_normal_(rng_);
  if (r.odometry_noise_omega > 0.0) t.omega += r.odometry_noise_omega * unit_normal_(rng_);
  return t;
}

Pose2 World::estimated_pose() {
  Pose2 p = robot().pose;
  const RobotSpec& r = scenario_.robot;
  if (r.localization_error_sigma_xy > 0.0) {
    p.x += localization_x_.at(time_s(), rng_);
    p.y += localization_y_.at(time_s(), rng_);
  }
  if (r.localization_error_sigma_theta > 0.0) p.theta += localization_theta_.at(time_s(), rng_);
  if (r.pose_noise_xy > 0.0) {
    p.x += r.pose_noise_xy * unit_normal_(rng_);
    p.y += r.pose_noise_xy * unit_normal_(rng_);
  }
  if (r.pose_noise_theta > 0.0) p.theta += r.pose_noise_theta * unit_normal_(rng_);
  return p;
}

std::vector<AgentTruth> World::agents() const {
  std::vector<AgentTruth> out;
  out.reserve(agents_.size());
  const double t = time_s();
  for (const auto& ap : agents_) {
    const Agent& a = *ap;
    const AgentPose pose = evaluate_agent(a, t);
    AgentTruth g;
    g.id = a.id;
    g.kind = a.kind;
    // Legs straddle the analytic body centre; single bodies report where Box2D put them.
    g.position = a.bodies.size() == 2 ? pose.center : body_position(a, 0);
    g.velocity = pose.velocity;
    if (a.kind == AgentKind::person) {
      g.radius = a.extent;
      if (a.bodies.size() == 2)
        for (std::size_t k = 0; k < 2; ++k) g.legs.push_back({body_position(a, k), a.person->leg_radius});
    } else if (a.kind == AgentKind::cylinder) {
      g.radius = a.obstacle->radius;
    } else {
      BoxShape box{g.position, a.obstacle->size, a.box_angle};
      g.polygon = box.corners();
      g.radius = 0.5 * a.obstacle->size.norm();
    }
    out.push_back(std::move(g));
  }
  return out;
}

int World::far_disc_count() const { return far_discs_->far_count(); }

std::vector<std::array<double, 4>> World::mover_fat_aabbs() const {
  std::vector<std::array<double, 4>> out;
  for (const auto& a : agents_)
    for (int disc : a->discs)
      if (disc >= 0) {
        const b2AABB box = far_discs_->fat_aabb(disc);
        out.push_back({box.lowerBound.x, box.lowerBound.y, box.upperBound.x, box.upperBound.y});
      }
  return out;
}

Vec2 World::body_position(const Agent& a, std::size_t k) const {
  return a.discs[k] >= 0 ? from_b2(far_discs_->position(a.discs[k])) : from_b2(a.bodies[k]->GetPosition());
}

double World::clearance() const {
  const Vec2 p = from_b2(robot_->GetPosition());
  double d = distance_to_map(p, scenario_.map);
  for (const auto& c : spawned_circles_) d = std::min(d, distance_to_disc(p, c.center, c.radius));
  for (const auto& b : spawned_boxes_) d = std::min(d, distance_to_convex_polygon(p, b.corners()));
  // The shapes agents() reports, read from the bodies without building AgentTruths: legs
  // (two bodies), box obstacles (their polygon) and discs, in agents() order.
  for (const auto& ap : agents_) {
    const Agent& a = *ap;
    const Vec2 body = body_position(a, 0);
    if (a.bodies.size() == 2) {
      for (std::size_t k = 0; k < 2; ++k) d = std::min(d, distance_to_disc(p, body_position(a, k), a.person->leg_radius));
    } else if (a.kind == AgentKind::box) {
      d = std::min(d, distance_to_convex_polygon(p, BoxShape{body, a.obstacle->size, a.box_angle}.corners()));
    } else {
      d = std::min(d, distance_to_disc(p, body, a.kind == AgentKind::person ? a.extent : a.obstacle->radius));
    }
  }
  return d - scenario_.robot.radius;
}

}  // namespace sidestep::sim
