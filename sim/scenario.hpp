#pragma once
/// A scenario: everything one trial's world is built from, parsed and validated from a
/// scenario YAML file (scenarios/*.yaml). The schema, with every key and its default, is
/// documented in scenarios/README.md and mirrored field by field below.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "sim/param_reader.hpp"
#include "tracker/scan.hpp"

namespace sidestep::sim {

using Vec2 = Eigen::Vector2d;

/// A filled, possibly rotated rectangle.
struct BoxShape {
  Vec2 center = Vec2::Zero();  ///< [m]
  Vec2 size = Vec2::Ones();    ///< [m] full side lengths (x, y) before rotation
  double angle = 0.0;          ///< [rad] CCW rotation about the centre
  std::vector<Vec2> corners() const;  ///< the four corners, CCW
};

/// A filled disc (the paper's spheres and cylinders).
struct CircleShape {
  Vec2 center = Vec2::Zero();  ///< [m]
  double radius = 0.5;         ///< [m]
};

/// The KNOWN static map (what SLAM would have built; random new obstacles are not in it).
struct MapSpec {
  std::vector<std::vector<Vec2>> walls;  ///< `map.walls`: open polylines of zero thickness [m]
  std::vector<BoxShape> boxes;           ///< `map.boxes`
  std::vector<CircleShape> circles;      ///< `map.circles`
  Vec2 bounds_min = Vec2::Zero();        ///< `map.bounds.min` [m] extent of the grid and of valid goals
  Vec2 bounds_max = Vec2::Zero();        ///< `map.bounds.max` [m]
  double grid_resolution = 0.05;         ///< `map.grid_resolution` [m] occupancy grid cell side
};

/// Turtlebot-2 (Kobuki); anchors.md "Hardware the paper used". The one copy of the robot's
/// limits: a trial's planner and global planner take theirs from here (bench/stack_context).
struct RobotSpec {
  Pose2 start;                    ///< `robot.start: [x, y, theta]` [m, m, rad]
  double radius = 0.177;          ///< `robot.radius` [m] circular footprint
  double wheel_separation = 0.23; ///< `robot.wheel_separation` [m] (recorded; the model is a unicycle)
  double max_v = 0.7;             ///< `robot.max_v` [m/s] Kobuki limit
  double max_v_backwards = 0.2;   ///< `robot.max_v_backwards` [m/s] the planner's (TEB max_vel_x_backwards)
  double max_omega = std::numbers::pi;  ///< `robot.max_omega` [rad/s]
  double max_acc_v = 1.0;         ///< `robot.max_acc_v` [m/s^2] chosen (Kobuki is about 1)
  double max_acc_omega = 2.0;     ///< `robot.max_acc_omega` [rad/s^2] chosen
  double pose_noise_xy = 0.0;     ///< `robot.pose_noise_xy` [m] sigma of the estimated pose (paper: AMCL)
  double pose_noise_theta = 0.0;  ///< `robot.pose_noise_theta` [rad] sigma

  /// Every field but `start` (scenario geometry, read and checked with the goals).
  template <class A>
  void serialize(A& a) {
    a.field("radius", radius, "m", "(0, inf)", "Turtlebot-2 footprint (anchors.md)");
    a.field("wheel_separation", wheel_separation, "m", "(0, inf)", "Kobuki; recorded, the model is a unicycle");
    a.field("max_v", max_v, "m/s", "(0, inf)", "Kobuki limit (paper: 0.7 m/s)");
    a.field("max_v_backwards", max_v_backwards, "m/s", "[0, inf)", "TEB max_vel_x_backwards, upstream 0.2");
    a.field("max_omega", max_omega, "rad/s", "(0, inf)", "Kobuki, about pi");
    a.field("max_acc_v", max_acc_v, "m/s^2", "(0, inf)", "chosen; the Kobuki's is about 1");
    a.field("max_acc_omega", max_acc_omega, "rad/s^2", "(0, inf)", "chosen");
    a.field("pose_noise_xy", pose_noise_xy, "m", "[0, inf)", "ours: sigma of the estimated pose (paper: AMCL)");
    a.field("pose_noise_theta", pose_noise_theta, "rad", "[0, inf)", "ours: sigma of the estimated heading");
  }
};

struct GoalSpec {
  std::vector<Vec2> points;  ///< `goals.points` [m] reached in sequence
  double tolerance = 0.3;    ///< `goals.tolerance` [m] robot centre to goal
};

/// Hokuyo UTM-30LX-like scanner (paper Sec. IV: 20 m, 100 ms, 0.36 deg).
struct LidarSpec {
  double fov_deg = 270.0;        ///< `lidar.fov_deg` [deg], centred on the heading
  double increment_deg = 0.36;   ///< `lidar.increment_deg` [deg]
  double range_min = 0.02;       ///< `lidar.range_min` [m]
  double range_max = 20.0;       ///< `lidar.range_max` [m]
  double rate_hz = 10.0;         ///< `lidar.rate_hz` [Hz] = the control rate
  double noise_sigma = 0.01;     ///< `lidar.noise_sigma` [m] Gaussian range noise
  double dropout_prob = 0.0;     ///< `lidar.dropout_prob` [-] a beam reads NaN
  int beam_count() const;        ///< round(fov/increment) + 1 (751 for 270/0.36)
  double angle_min() const;      ///< [rad] -fov/2
  double angle_increment() const;  ///< [rad]
};

struct PhysicsSpec {
  double rate_hz = 100.0;        ///< `physics.rate_hz` [Hz] fixed Box2D step; a multiple of lidar.rate_hz
  int velocity_iterations = 8;   ///< `physics.velocity_iterations` (Box2D manual's suggestion)
  int position_iterations = 3;   ///< `physics.position_iterations`
};

enum class PathEnd { stop, loop };  ///< after the last waypoint: stay, or drive back to the first

/// A waypoint route walked at constant speed, shared by moving obstacles and people.
struct RouteSpec {
  std::vector<Vec2> points;       ///< `path` / `route` [m]; one point = standing still
  double speed = 0.5;             ///< `speed` [m/s]
  PathEnd at_end = PathEnd::stop; ///< `at_end: stop|loop`
  double start_delay_s = 0.0;     ///< `start_delay_s` [s] after t = 0 (or after the trigger)
  double trigger_distance = 0.0;  ///< `trigger_distance` [m] start when the robot is this close; 0 = off
};

enum class ObstacleShape { cylinder, box };

/// A rigid moving obstacle (Exp. 2's obstacle coming head-on). Does not react to the robot.
struct MovingObstacleSpec {
  ObstacleShape shape = ObstacleShape::cylinder;  ///< `shape: cylinder|box`
  double radius = 0.3;          ///< `radius` [m] (cylinder)
  Vec2 size = Vec2(0.5, 0.5);   ///< `size: [w, h]` [m] (box; aligned with the direction of travel)
  RouteSpec route;              ///< `path`, `speed` (default 0.8), `at_end`, `start_delay_s`, `trigger_distance`
};

enum class PersonModel { legs, cylinder };

/// A walking (or standing) person. Legs model: two discs that alternate with a stride that
/// follows the walking speed (step length = speed * step_time), like arena-rosnav's
/// pedsim legs (step time 0.6 s) but with a thinner leg (0.06 m).
struct PersonSpec {
  PersonModel model = PersonModel::legs;  ///< `model: legs|cylinder`
  RouteSpec route;                ///< `route`, `speed` (0.5), `at_end`, `start_delay_s`, `trigger_distance`
  double leg_radius = 0.06;       ///< `leg_radius` [m]
  double leg_spacing = 0.2;       ///< `leg_spacing` [m] lateral centre-to-centre distance of the legs
  double step_time = 0.6;         ///< `step_time` [s] one step (arena-rosnav)
  double body_radius = 0.25;      ///< `body_radius` [m] cylinder model, and the metric radius
  double heading = 0.0;           ///< `heading` [rad] facing direction while standing with one route point
};

/// New static obstacles NOT in the known map, spawned at random in a named region.
struct SpawnRegionSpec {
  std::string name;                  ///< `name` (top, middle, bottom, ...)
  Vec2 min = Vec2::Zero();           ///< `min: [x, y]` [m] centres are drawn uniformly in [min, max]
  Vec2 max = Vec2::Zero();           ///< `max: [x, y]` [m]
  int count = 0;                     ///< `count`
  double circle_fraction = 0.5;      ///< `circle_fraction` [-] probability a spawn is a circle (else a box)
  Vec2 radius_range = Vec2(0.15, 0.3);  ///< `radius: [lo, hi]` [m] circle radius
  Vec2 side_range = Vec2(0.3, 0.6);     ///< `side: [lo, hi]` [m] box side lengths
};

struct RandomizationSpec {
  double start_xy = 0.0;         ///< `start_xy` [m] start jitter, uniform in +-
  double start_theta = 0.0;      ///< `start_theta` [rad] heading jitter, uniform in +-
  double lateral_offset = 0.0;   ///< `lateral_offset` [m] each moving obstacle's path shifted sideways, uniform +-
  double timing_offset_s = 0.0;  ///< `timing_offset_s` [s] added to every start delay, uniform in [0, x]
  double keep_clear = 1.0;       ///< `keep_clear` [m] spawned shapes stay this far from the start and goals
  double min_gap = 0.5;          ///< `min_gap` [m] spawned shapes keep this gap to every other shape, so the
                                 ///< route stays passable (> robot diameter 0.354 m)
  int max_attempts = 2000;       ///< `max_attempts` rejection-sampling draws per spawned shape
  std::vector<SpawnRegionSpec> spawn;  ///< `spawn`
};

struct Scenario {
  std::filesystem::path file;    ///< the YAML it came from
  MapSpec map;
  RobotSpec robot;
  GoalSpec goals;
  double time_limit_s = 60.0;    ///< `time_limit_s` [s] sim time
  LidarSpec lidar;
  PhysicsSpec physics;
  std::vector<MovingObstacleSpec> obstacles;  ///< `obstacles`
  std::vector<PersonSpec> people;             ///< `people`
  RandomizationSpec randomization;            ///< `randomization`
  YAML::Node experiment;         ///< `experiment:` kept verbatim for the experiment runner (null if absent)
  int experiment_line = 0;       ///< its 1-based line, 0 if absent
  /// The leaves of the `tracker:` and `planner:` blocks (keys "tracker.x.y"), `--set`s
  /// included; bench/params applies them over a stack's preset and rejects unknown keys.
  std::vector<ParamValue> params;

  int ticks_per_control() const;  ///< physics ticks per 10 Hz control period
};

/// Loads, applies `--set` overrides ("dotted.key.0.sub=value", value parsed as YAML), and
/// validates. Throws InputError naming the file, key, line and value for: unknown or missing
/// keys, wrong types, NaN/inf, negative radii or sizes, a start inside a wall or obstacle,
/// goals outside the map or inside geometry, inconsistent rates; unknown override paths.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});

/// Same, from YAML text (tests); `file` names it in error messages.
Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides = {});

}  // namespace sidestep::sim
