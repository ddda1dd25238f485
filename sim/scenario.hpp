#pragma once
/// A scenario: everything one trial's world is built from, parsed and validated from a
/// scenario YAML file (scenarios/*.yaml). The schema, with every key and its default, is
/// documented in scenarios/README.md and mirrored field by field below.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "sim/param_reader.hpp"
#include "core/scan.hpp"

namespace sidestep::sim {

using sidestep::Vec2;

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
/// limits: a trial's planner and global planner take theirs from here (bench/trial/stack_context).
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
  double odometry_noise_v = 0.0;      ///< `robot.odometry_noise_v` [m/s] sigma of the velocity the stack reads
                                      ///< (ours: wheel odometry; 0 = ground truth)
  double odometry_noise_omega = 0.0;  ///< `robot.odometry_noise_omega` [rad/s] sigma, likewise
  double localization_error_sigma_xy = 0.0;     ///< `robot.localization_error_sigma_xy` [m] stationary sigma of a
                                                ///< first-order Gauss-Markov pose error per axis (AMCL-like drift; 0 = off)
  double localization_error_sigma_theta = 0.0;  ///< `robot.localization_error_sigma_theta` [rad] likewise for heading
  double localization_error_tau_s = 5.0;        ///< `robot.localization_error_tau_s` [s] its correlation time (ours:
                                                ///< AMCL corrects over seconds)

  /// Every field but `start` (scenario geometry, read and checked with the goals).
  template <class A>
  void serialize(A& a) {
    a.field("radius", radius, "m", "(0, inf)", "Turtlebot-2 footprint (anchors.md)");
    a.field("wheel_separation", wheel_separation, "m", "(0, inf)", "Kobuki; recorded, the model is a unicycle");
    // max_v and max_omega: [kMinRobotSpeed, kMaxSpeed] of core/limits.hpp
    a.field("max_v", max_v, "m/s", "[0.01, 100]", "Kobuki limit (paper: 0.7 m/s)");
    a.field("max_v_backwards", max_v_backwards, "m/s", "[0, inf)", "TEB max_vel_x_backwards, upstream 0.2");
    a.field("max_omega", max_omega, "rad/s", "[0.01, 100]", "Kobuki, about pi");
    a.field("max_acc_v", max_acc_v, "m/s^2", "(0, inf)", "chosen; the Kobuki's is about 1");
    a.field("max_acc_omega", max_acc_omega, "rad/s^2", "(0, inf)", "chosen");
    a.field("pose_noise_xy", pose_noise_xy, "m", "[0, inf)", "ours: sigma of the estimated pose (paper: AMCL)");
    a.field("pose_noise_theta", pose_noise_theta, "rad", "[0, inf)", "ours: sigma of the estimated heading");
    a.field("odometry_noise_v", odometry_noise_v, "m/s", "[0, inf)", "ours: sigma of the odometry velocity");
    a.field("odometry_noise_omega", odometry_noise_omega, "rad/s", "[0, inf)", "ours: sigma, likewise");
    a.field("localization_error_sigma_xy", localization_error_sigma_xy, "m", "[0, inf)",
            "ours: Gauss-Markov pose error per axis (AMCL-like drift; 0 = off)");
    a.field("localization_error_sigma_theta", localization_error_sigma_theta, "rad", "[0, inf)",
            "ours: likewise for the heading");
    a.field("localization_error_tau_s", localization_error_tau_s, "s", "(0, inf)",
            "ours: its correlation time (AMCL corrects over seconds)");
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

  /// Every field; the reader also checks the beam count (kMaxBeams) and range_max > range_min.
  template <class A>
  void serialize(A& a) {
    a.field("fov_deg", fov_deg, "deg", "(0, 360]", "Hokuyo UTM-30LX 270 deg (anchors.md)");
    a.field("increment_deg", increment_deg, "deg", "(0, inf)", "paper Sec. IV: 0.36 deg");
    a.field("range_min", range_min, "m", "[0, inf)", "Hokuyo UTM-30LX 0.02 m");
    a.field("range_max", range_max, "m", "(0, inf)", "paper Sec. IV: 20 m");
    // rate_hz: at most kMaxPhysicsRateHz of core/limits.hpp
    a.field("rate_hz", rate_hz, "Hz", "[0.001, 10000]", "paper Sec. IV: 100 ms scans; the control rate");
    a.field("noise_sigma", noise_sigma, "m", "[0, inf)", "ours: Gaussian range noise (UTM-30LX: about 0.01-0.03)");
    a.field("dropout_prob", dropout_prob, "-", "[0, 1)", "ours: a beam reads NaN");
  }
};

struct PhysicsSpec {
  double rate_hz = 100.0;        ///< `physics.rate_hz` [Hz] fixed Box2D step; a multiple of lidar.rate_hz
  int velocity_iterations = 8;   ///< `physics.velocity_iterations` (Box2D manual's suggestion)
  int position_iterations = 3;   ///< `physics.position_iterations`
  /// `physics.far_movers_outside_box2d`: kinematic discs (legs, cylinders) beyond the robot's
  /// reach in a step are stepped outside b2World::Step with its arithmetic (sim/far_discs.hpp);
  /// false: Box2D steps every body, the reference it must equal
  bool far_movers_outside_box2d = true;

  /// Every field; the reader also checks that rate_hz is a whole multiple of lidar.rate_hz.
  template <class A>
  void serialize(A& a) {
    // rate_hz: at most kMaxPhysicsRateHz, iterations at most kMaxSolverIterations (core/limits.hpp)
    a.field("rate_hz", rate_hz, "Hz", "[0.001, 10000]", "ours: a fixed Box2D step, 10 per scan");
    a.field("velocity_iterations", velocity_iterations, "-", "[1, 100]", "Box2D manual's suggestion, 8");
    a.field("position_iterations", position_iterations, "-", "[1, 100]", "Box2D manual's suggestion, 3");
    a.field("far_movers_outside_box2d", far_movers_outside_box2d, "", "",
            "ours: the same bits as b2World::Step, less work in a crowd (issue 14)");
  }
};

enum class PathEnd { stop, loop };  ///< after the last waypoint: stay, or drive back to the first

/// How a mover walks its route (sim/motion_profile.hpp); random parts come from the trial's generator.
enum class MotionProfile { constant, stop_and_go, weave, random_turns };
constexpr std::array<std::pair<MotionProfile, const char*>, 4> enum_names(MotionProfile) {
  return {{{MotionProfile::constant, "constant"}, {MotionProfile::stop_and_go, "stop_and_go"},
           {MotionProfile::weave, "weave"}, {MotionProfile::random_turns, "random_turns"}}};
}

/// `motion:` of an obstacle or person. Offsets are taken across the current route segment.
struct MotionSpec {
  MotionProfile profile = MotionProfile::constant;  ///< `profile: constant|stop_and_go|weave|random_turns`
  double walk_s = 2.0;           ///< `walk_s` [s] stop_and_go: walk this long (T1), ours
  double stop_s = 1.0;           ///< `stop_s` [s] stop_and_go: then stand this long (T2), ours
  double amplitude = 0.3;        ///< `amplitude` [m] weave: peak lateral offset, ours
  double period_s = 4.0;         ///< `period_s` [s] weave: one full sway, ours
  double turn_interval_s = 2.0;  ///< `turn_interval_s` [s] random_turns: mean time between turns (Poisson), ours
  double turn_max = 0.5;         ///< `turn_max` [rad] random_turns: heading off the route, uniform in +-, below pi/2
  double speed_jitter = 0.0;     ///< `speed_jitter` [m/s] per-trial speed change, uniform in +-, floored at 0

  /// turn_max must also stay below pi/2 (checked by the reader).
  template <class A>
  void serialize(A& a) {
    a.field("profile", profile, "", "", "how the mover walks its route (sim/motion_profile.hpp)");
    a.field("walk_s", walk_s, "s", "(0, inf)", "ours: stop_and_go walks this long (T1)");
    a.field("stop_s", stop_s, "s", "[0, inf)", "ours: stop_and_go then stands this long (T2)");
    a.field("amplitude", amplitude, "m", "[0, inf)", "ours: weave's peak lateral offset");
    a.field("period_s", period_s, "s", "(0, inf)", "ours: weave's full sway");
    a.field("turn_interval_s", turn_interval_s, "s", "(0, inf)", "ours: random_turns' mean time between turns");
    a.field("turn_max", turn_max, "rad", "[0, inf)", "ours: random_turns' heading off the route, below pi/2");
    a.field("speed_jitter", speed_jitter, "m/s", "[0, inf)", "ours: per-trial speed change, uniform in +-");
  }
};

/// A waypoint route walked at constant speed, shared by moving obstacles and people.
struct RouteSpec {
  std::vector<Vec2> points;       ///< `path` / `route` [m]; one point = standing still
  double speed = 0.5;             ///< `speed` [m/s]
  PathEnd at_end = PathEnd::stop; ///< `at_end: stop|loop`
  double start_delay_s = 0.0;     ///< `start_delay_s` [s] after t = 0 (or after the trigger)
  double trigger_distance = 0.0;  ///< `trigger_distance` [m] start when the robot is this close; 0 = off
  MotionSpec motion;              ///< `motion`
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
/// scripted: walks its route (and motion profile) blind; social_force: reacts (sim/social_force.hpp).
enum class PersonBehaviour { scripted, social_force };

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
  PersonBehaviour behaviour = PersonBehaviour::scripted;  ///< `behaviour: scripted|social_force`
  double robot_awareness = 1.0;   ///< `robot_awareness` [-] social_force: scales the robot's repulsion, 0 = ignores
                                  ///< the robot (ours; arena-rosnav varies force_factor_robot per scene)
};

/// `social_force:` parameters of every social_force person: Helbing & Molnar 1995 with the
/// pedsim names and the defaults arena-rosnav spawns its pedestrians with.
struct SocialForceSpec {
  double force_factor_desired = 1.0;   ///< `force_factor_desired` [-] goal attraction (arena-rosnav)
  double force_factor_obstacle = 1.0;  ///< `force_factor_obstacle` [-] walls and static shapes (arena-rosnav)
  double force_factor_social = 5.0;    ///< `force_factor_social` [-] other people and movers (arena-rosnav)
  double force_factor_robot = 5.0;     ///< `force_factor_robot` [-] the robot, met like one more pedestrian: as
                                       ///< force_factor_social (srl pedsim counts the robot among the agents)
  double relaxation_time = 0.5;        ///< `relaxation_time` [s] tau of the goal attraction (pedsim)
  double force_sigma_obstacle = 0.8;   ///< `force_sigma_obstacle` [m] decay length of the obstacle force (pedsim)
  double lambda_importance = 2.0;      ///< `lambda_importance` [-] velocity vs position in the interaction (pedsim)
  double gamma = 0.35;                 ///< `gamma` [-] interaction range per interaction length (pedsim)
  double n = 2.0;                      ///< `n` [-] angular width of the sideways force (pedsim)
  double n_prime = 3.0;                ///< `n_prime` [-] angular width of the braking force (pedsim)
  double neighbourhood_range = 10.0;   ///< `neighbourhood_range` [m] others farther away are ignored (ours)
  double max_speed_ratio = 1.3;        ///< `max_speed_ratio` [-] speed cap over the route speed (Helbing & Molnar 1995)
  double waypoint_radius = 0.3;        ///< `waypoint_radius` [m] a route point counts as reached (ours)

  template <class A>
  void serialize(A& a) {
    a.field("force_factor_desired", force_factor_desired, "-", "[0, inf)", "arena-rosnav: goal attraction");
    a.field("force_factor_obstacle", force_factor_obstacle, "-", "[0, inf)", "arena-rosnav: walls and static shapes");
    a.field("force_factor_social", force_factor_social, "-", "[0, inf)", "arena-rosnav: other people and movers");
    a.field("force_factor_robot", force_factor_robot, "-", "[0, inf)", "the robot as one more pedestrian (srl pedsim)");
    a.field("relaxation_time", relaxation_time, "s", "(0, inf)", "pedsim: tau of the goal attraction");
    a.field("force_sigma_obstacle", force_sigma_obstacle, "m", "(0, inf)", "pedsim: decay of the obstacle force");
    a.field("lambda_importance", lambda_importance, "-", "[0, inf)", "pedsim: velocity vs position");
    a.field("gamma", gamma, "-", "(0, inf)", "pedsim: interaction range per interaction length");
    a.field("n", n, "-", "[0, inf)", "pedsim: angular width of the sideways force");
    a.field("n_prime", n_prime, "-", "[0, inf)", "pedsim: angular width of the braking force");
    a.field("neighbourhood_range", neighbourhood_range, "m", "(0, inf)", "ours: others farther away are ignored");
    a.field("max_speed_ratio", max_speed_ratio, "-", "[1, inf)", "Helbing & Molnar 1995: speed cap over the route's");
    a.field("waypoint_radius", waypoint_radius, "m", "(0, inf)", "ours: a route point counts as reached");
  }
};

/// `delays:` what the stack sees and commands arrives late. Whole physics ticks: a delay of
/// d seconds is round(d * physics.rate_hz) ticks, halves away from zero (sim/delay_line.hpp).
/// Whether the stack knows the delays and predicts across them (DelaySpec::compensation).
enum class LatencyCompensation { none, predict };
constexpr std::array<std::pair<LatencyCompensation, const char*>, 2> enum_names(LatencyCompensation) {
  return {{{LatencyCompensation::none, "none"}, {LatencyCompensation::predict, "predict"}}};
}

struct DelaySpec {
  double perception_s = 0.0;   ///< `perception_s` [s] a scan reaches the stack this late (keeps its capture stamp)
  double actuation_s = 0.0;    ///< `actuation_s` [s] a command reaches the wheels this late
  double jitter_s = 0.0;       ///< `jitter_s` [s] each delay varies uniformly by +- this, per scan and per command
  double compute_scale = 0.0;  ///< `compute_scale` [-] commands also wait this times the measured perceive + plan
                               ///< wall time; > 0 makes the trial non-deterministic (ours, issue 11)
  /// `compensation` (ours, issue 12): with `predict` the stack is told the nominal
  /// perception_s and actuation_s and plans from the state its command will meet
  /// (bench/trial/latency_compensation.hpp); `none` (default) tells it nothing (a stack with
  /// planner.delay_estimate.enabled, as in the experiments preset, then measures the actuation delay).
  LatencyCompensation compensation = LatencyCompensation::none;

  template <class A>
  void serialize(A& a) {
    a.field("perception_s", perception_s, "s", "[0, inf)", "ours: a scan reaches the stack this late");
    a.field("actuation_s", actuation_s, "s", "[0, inf)", "ours: a command reaches the wheels this late");
    a.field("jitter_s", jitter_s, "s", "[0, inf)", "ours: each delay varies uniformly by +- this");
    a.field("compute_scale", compute_scale, "-", "[0, inf)", "ours: x measured compute time; > 0 not deterministic");
    a.field("compensation", compensation, "", "", "ours: none, or predict across the known delays");
  }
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
  DelaySpec delays;                           ///< `delays`
  SocialForceSpec social_force;               ///< `social_force`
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
