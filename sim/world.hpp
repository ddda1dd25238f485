#pragma once
/// The simulated world of one trial: a zero-gravity Box2D world with the known map, the
/// randomly spawned new obstacles, scripted moving obstacles and people (kinematic bodies
/// that do not react to the robot) and the Turtlebot-2 (a dynamic body, so touching
/// anything is a real Box2D contact = a collision). Physics steps at a fixed rate with
/// fixed iteration counts; the 10 Hz control loop runs in lockstep; time is a tick count.
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/localization_error.hpp"
#include "sim/scenario.hpp"
#include "sim/social_force.hpp"
#include "core/grid.hpp"
#include "core/scan.hpp"

class b2World;
class b2Body;
struct b2RayCastInput;

namespace sidestep::sim {

class FarDiscs;

/// The KNOWN map rasterized: cells whose centre lies within half a cell diagonal of a
/// wall, box or circle are occupied.
OccupancyGrid rasterize_known_map(const MapSpec& map);

/// Ground truth of the robot.
struct RobotTruth {
  Pose2 pose;          ///< [m, m, rad]
  double v = 0.0;      ///< [m/s] body velocity along the heading
  double omega = 0.0;  ///< [rad/s]
};

enum class AgentKind { person, cylinder, box };
const char* to_string(AgentKind k);

/// Ground truth of one moving thing.
struct AgentTruth {
  std::int64_t id = 0;                 ///< obstacles 0..n-1, then people n..n+m-1
  AgentKind kind = AgentKind::person;
  Vec2 position = Vec2::Zero();        ///< [m] centre
  Vec2 velocity = Vec2::Zero();        ///< [m/s]
  double radius = 0.0;                 ///< [m] bounding radius (person: legs' extent or body)
  std::vector<CircleShape> legs;       ///< person (legs model): the two leg discs
  std::vector<Vec2> polygon;           ///< box: corners, CCW
};

/// What the robot touched first: the first Box2D contact of the robot's disc. Discs (legs,
/// cylinders, circles) touch at a zero gap; walls and boxes carry Box2D 2.4's collision skin
/// b2_polygonRadius = 0.01 m, so their contact begins at a gap of up to 1 cm (the lidar and
/// clearance() use the exact geometry).
/// active: the robot drove faster than kPassiveSpeed at contact (or touched static geometry);
/// passive: a mover walked into a robot that had (nearly) stopped.
enum class CollisionKind { active, passive };
const char* to_string(CollisionKind k);
inline constexpr double kPassiveSpeed = 0.05;  ///< [m/s] issue 11: at or below this the robot counts as stopped

struct CollisionInfo {
  bool happened = false;
  std::string with;     ///< "wall 2", "box 0", "circle 1", "spawned 3", "obstacle 0", "person 1"
  std::int64_t tick = 0;  ///< physics tick of the first contact
  double robot_speed = 0.0;  ///< [m/s] |v| of the robot during that tick
  CollisionKind kind = CollisionKind::active;
};

class World {
 public:
  /// Builds the world; every random draw (start jitter, offsets, spawned obstacles, sensor
  /// and pose noise) comes from `rng`, which must outlive the world. Throws InputError if
  /// the spawn regions cannot hold their obstacles. `scenario` and `rng` must outlive the world.
  World(const Scenario& scenario, std::mt19937_64& rng);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Commanded unicycle velocities; saturated to max_v / max_omega. Each physics tick moves
  /// the actual velocities toward them within max_acc_v / max_acc_omega and sets them as
  /// the robot body's velocity, so contacts are real.
  void set_command(double v, double omega);
  /// One physics tick (1 / physics.rate_hz).
  void step_physics_tick();
  /// Physics ticks up to the next control tick (physics.rate_hz / lidar.rate_hz of them).
  void step_control_period();

  /// One lidar scan at the current instant: per beam b2World::RayCast's closest hit against
  /// every fixture but the robot's (far discs, whose bodies lag, cast apart: sim/far_discs.hpp);
  /// no return = +inf, below range_min or dropout =
  /// NaN; Gaussian range noise. stamp = sim time, sensor_pose = ground-truth robot pose.
  Scan scan();
  /// The same into an existing Scan (reuses its buffer). Each beam tests only the shapes
  /// whose bearing cone holds it and takes b2World::RayCast's result (same bits; see lidar.cpp).
  void scan_into(Scan& out);
  /// The same scan with one b2World::RayCast per beam over the whole broadphase (and every
  /// far disc): the reference scan_into() must equal bit for bit (tests, benchmarks).
  void scan_brute_force_into(Scan& out);

  RobotTruth robot() const;
  /// What the stack reads as the robot's velocity: ground truth plus Gaussian noise of
  /// robot.odometry_noise_v / _omega (drawn only when above 0); the pose is ground truth.
  RobotTruth odometry();
  /// The pose handed to the stack: ground truth plus the slowly varying localization error
  /// (robot.localization_error_*, a Gauss-Markov process per axis) plus white Gaussian noise
  /// (robot.pose_noise_*); both 0 by default. The paper localized with AMCL on the SLAM map.
  Pose2 estimated_pose();
  std::vector<AgentTruth> agents() const;

  /// Kinematic discs stepped outside b2World::Step now (physics.far_movers_outside_box2d).
  int far_disc_count() const;
  /// The broadphase fat AABBs of the agents' disc bodies as Box2D would have them, far discs
  /// included (tests: they decide when contacts exist).
  std::vector<std::array<double, 4>> mover_fat_aabbs() const;

  bool collided() const { return collision_.happened; }
  const CollisionInfo& collision() const { return collision_; }
  /// [m] gap between the robot's footprint and the nearest static shape (known or spawned)
  /// or agent; negative when overlapping.
  double clearance() const;

  std::int64_t tick() const { return tick_; }   ///< physics ticks since start
  double time_s() const;                         ///< [s] tick * physics period
  double physics_period() const { return dt_; }  ///< [s]
  double control_period() const;                 ///< [s]
  const Scenario& scenario() const { return scenario_; }
  Pose2 start_pose() const { return start_; }    ///< after the start jitter
  const OccupancyGrid& known_grid() const { return grid_; }
  const MapSpec& known_map() const { return scenario_.map; }
  const std::vector<CircleShape>& spawned_circles() const { return spawned_circles_; }
  const std::vector<BoxShape>& spawned_boxes() const { return spawned_boxes_; }
  /// The moving obstacles' routes after the lateral offset (for drawing / tests).
  const std::vector<RouteSpec>& obstacle_routes() const { return obstacle_routes_; }

  struct Agent;           // internal
  class ContactLog;       // internal
  struct BeamCandidates;  // internal (lidar.cpp)

 private:
  void build_static();
  void spawn_random_obstacles();
  void build_agents();
  void drive_agents_to(double t_next);
  void step_social_agents(double t_next);
  void prepare_agent_motion(Agent& a);
  void drive_robot();
  void prepare_lidar();
  void collect_beam_candidates();
  void fill_scan(Scan& out, bool cull);
  /// The nearest far disc's fraction along beam `beam` (-1: none); lidar.cpp.
  float far_disc_fraction(int beam, const b2RayCastInput& in, bool cull) const;
  Vec2 body_position(const Agent& a, std::size_t k) const;  ///< of a.bodies[k], far discs included

  const Scenario& scenario_;
  std::mt19937_64& rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  GaussMarkovError localization_x_, localization_y_, localization_theta_;
  std::uniform_real_distribution<double> unit_uniform_{0.0, 1.0};
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactLog> contacts_;
  std::unique_ptr<FarDiscs> far_discs_;  // sim/far_discs.hpp
  b2Body* robot_ = nullptr;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<std::string> fixture_names_;  // fixture user data = index + 1
  std::vector<CircleShape> spawned_circles_;
  std::vector<BoxShape> spawned_boxes_;
  std::vector<RouteSpec> obstacle_routes_;
  StaticGeometry social_geometry_;  // what social_force people keep off (known map and spawned shapes)
  OccupancyGrid grid_;
  std::vector<Vec2> beam_directions_;  // unit vectors of the beams in the sensor frame
  Vec2 reach_min_ = Vec2::Zero();      // box holding every shape that can ever be hit
  Vec2 reach_max_ = Vec2::Zero();
  std::unique_ptr<BeamCandidates> beams_;  // per-scan shape lists (lidar.cpp)
  Pose2 start_;
  CollisionInfo collision_;
  double dt_ = 0.01;
  std::int64_t tick_ = 0;
  double cmd_v_ = 0.0, cmd_omega_ = 0.0;  // saturated command
  double v_ = 0.0, omega_ = 0.0;          // acceleration-limited actual
};

}  // namespace sidestep::sim
