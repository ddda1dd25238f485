// Scenario YAML reading: a strict reader (every key known, every value checked) and the
// cross-checks that need the whole scenario (start clear of walls, goals inside the map).
#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "sim/bounded_input.hpp"
#include "sim/geometry.hpp"
#include "core/input_error.hpp"
#include "core/limits.hpp"
#include "sim/motion.hpp"

namespace sidestep::sim {

int LidarSpec::beam_count() const { return static_cast<int>(std::lround(fov_deg / increment_deg)) + 1; }
double LidarSpec::angle_min() const { return -0.5 * fov_deg * std::numbers::pi / 180.0; }
double LidarSpec::angle_increment() const { return increment_deg * std::numbers::pi / 180.0; }
int Scenario::ticks_per_control() const { return static_cast<int>(std::lround(physics.rate_hz / lidar.rate_hz)); }

namespace {

std::string shown_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

int line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

/// The file name errors carry, and the error factory.
struct Source {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message,
                         const std::string& value) const {
    const int line = at.IsDefined() ? line_of(at) : 0;
    std::string msg = message;
    if (at.IsDefined() && line == 0) msg += " (set on the command line)";
    throw InputError(describe_input_error(file, line, key, msg, value));
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
    fail(at, key, message, yaml_brief(at));
  }
};

/// Reads one YAML mapping strictly: every key read is marked, finish() rejects the rest.
class MapReader {
 public:
  MapReader(const Source& src, const YAML::Node& node, std::string path)
      : src_(src), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) src_.fail(node_, path_.empty() ? "<root>" : path_, "expected a mapping");
  }

  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const Source& source() const { return src_; }

  bool has(const std::string& key) {
    used_.insert(key);
    return node_[key].IsDefined() && !node_[key].IsNull();
  }
  YAML::Node required(const std::string& key) {
    if (!has(key)) src_.fail(node_, key_path(key), "missing required key in this mapping");
    return node_[key];
  }

  double number(const std::string& key, double fallback) { return has(key) ? to_number(node_[key], key_path(key)) : fallback; }
  double number(const std::string& key) { return to_number(required(key), key_path(key)); }
  double non_negative(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (v < 0.0) src_.fail(node_[key], key_path(key), "must not be negative");
    return v;
  }
  double positive(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (!(v > 0.0)) src_.fail(node_[key], key_path(key), "must be positive");
    return v;
  }
  int integer(const std::string& key, int fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    try {
      if (n.IsScalar()) return n.as<int>();
    } catch (const YAML::Exception&) {
    }
    src_.fail(n, key_path(key), "expected an integer");
  }
  /// A number in [lo, hi] (core/limits.hpp bounds).
  double within(const std::string& key, double fallback, double lo, double hi) {
    const double v = number(key, fallback);
    if (!(v >= lo && v <= hi)) src_.fail(node_[key], key_path(key), "must be in [" + shown_number(lo) + ", " + shown_number(hi) + "]");
    return v;
  }
  int integer_within(const std::string& key, int fallback, int lo, int hi) {
    const int v = integer(key, fallback);
    if (v < lo || v > hi) src_.fail(node_[key], key_path(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string word(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar() || allowed.count(n.Scalar()) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
      src_.fail(n, key_path(key), "expected one of " + list);
    }
    return n.Scalar();
  }
  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    if (!node_[key].IsScalar()) src_.fail(node_[key], key_path(key), "expected a string");
    return node_[key].Scalar();
  }
  Vec2 vec2(const std::string& key) { return to_vec2(required(key), key_path(key)); }
  Vec2 vec2(const std::string& key, const Vec2& fallback) { return has(key) ? to_vec2(node_[key], key_path(key)) : fallback; }
  std::vector<Vec2> points(const std::string& key, std::size_t min_count) {
    const YAML::Node n = required(key);
    if (!n.IsSequence() || n.size() < min_count)
      src_.fail(n, key_path(key), "expected a list of at least " + std::to_string(min_count) + " [x, y] points");
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_vec2(n[i], key_path(key) + "." + std::to_string(i)));
    return out;
  }
  /// Each item of a list of mappings, read by `read(item_reader)`.
  template <class F>
  void each(const std::string& key, F read) {
    if (!has(key)) return;
    const YAML::Node n = node_[key];
    if (!n.IsSequence()) src_.fail(n, key_path(key), "expected a list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      MapReader item(src_, n[i], key_path(key) + "." + std::to_string(i));
      read(item);
      item.finish();
    }
  }
  MapReader child(const std::string& key) { return MapReader(src_, required(key), key_path(key)); }
  YAML::Node node(const std::string& key) { return node_[key]; }
  const YAML::Node& mapping() const { return node_; }
  const std::string& path() const { return path_; }
  /// 1-based line of `key` itself (not of its value), 0 if absent.
  int key_line(const std::string& key) const {
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) return line_of(kv.first);
    return 0;
  }

  void finish() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (used_.count(k) == 0) src_.fail(kv.first, key_path(k), "unknown key", k);
    }
  }

  double to_number(const YAML::Node& n, const std::string& path) const {
    double v = 0.0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) src_.fail(n, path, "expected a number");
    if (!std::isfinite(v)) src_.fail(n, path, "must be finite (NaN/inf given)");
    if (std::abs(v) > kMaxScenarioMagnitude)
      src_.fail(n, path, "magnitude above the limit of " + shown_number(kMaxScenarioMagnitude));
    return v;
  }
  Vec2 to_vec2(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 2) src_.fail(n, path, "expected [x, y]");
    return {to_number(n[0], path + ".0"), to_number(n[1], path + ".1")};
  }

 private:
  const Source& src_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

/// A block read through its visitor (sim/param_reader.hpp): strict keys, types and ranges.
template <class Spec>
void read_visited(const MapReader& m, Spec& spec) {
  const std::vector<ParamValue> values = flatten_params(m.mapping(), m.path());
  ParamReader reader(m.source().file, values, m.path());
  spec.serialize(reader);
  reader.finish();
}

MotionSpec read_motion(const MapReader& m) {
  MotionSpec motion;
  read_visited(m, motion);
  if (motion.turn_max >= 0.5 * std::numbers::pi)
    m.source().fail(m.mapping()["turn_max"], m.key_path("turn_max"),
                    "must be below pi/2 (the mover keeps heading along its route)");
  return motion;
}

RouteSpec read_route(MapReader& r, const std::string& points_key, double default_speed) {
  RouteSpec route;
  route.points = r.points(points_key, 1);
  route.speed = r.within("speed", default_speed, 0.0, kMaxSpeed);
  route.at_end = r.word("at_end", "stop", {"stop", "loop"}) == "loop" ? PathEnd::loop : PathEnd::stop;
  route.start_delay_s = r.non_negative("start_delay_s", 0.0);
  route.trigger_distance = r.non_negative("trigger_distance", 0.0);
  if (r.has("motion")) route.motion = read_motion(r.child("motion"));
  return route;
}

void read_map(MapReader m, MapSpec& map) {
  if (m.has("walls")) {
    const YAML::Node walls = m.node("walls");
    if (!walls.IsSequence()) m.source().fail(walls, m.key_path("walls"), "expected a list of polylines");
    std::size_t points = 0;  // counted before reading any: the whole scenario's bound holds them all
    for (const auto& line : walls) points += line.IsSequence() ? line.size() : 0;
    if (points > kMaxScenarioVertices)
      m.source().fail(walls, m.key_path("walls"), "has " + std::to_string(points) +
                      " [x, y] points, more than the scenario limit of " + std::to_string(kMaxScenarioVertices),
                      "");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const std::string path = m.key_path("walls") + "." + std::to_string(i);
      if (!walls[i].IsSequence() || walls[i].size() < 2)
        m.source().fail(walls[i], path, "expected a polyline of at least 2 [x, y] points");
      std::vector<Vec2> line;
      for (std::size_t j = 0; j < walls[i].size(); ++j) line.push_back(m.to_vec2(walls[i][j], path + "." + std::to_string(j)));
      map.walls.push_back(std::move(line));
    }
  }
  m.each("boxes", [&](MapReader& b) {
    BoxShape box;
    box.center = b.vec2("center");
    box.size = b.vec2("size");
    if (!(box.size.x() > 0.0 && box.size.y() > 0.0)) b.source().fail(b.node("size"), b.key_path("size"), "sides must be positive");
    box.angle = b.number("angle", 0.0);
    map.boxes.push_back(box);
  });
  m.each("circles", [&](MapReader& c) {
    CircleShape circle;
    circle.center = c.vec2("center");
    circle.radius = c.positive("radius", 0.5);
    map.circles.push_back(circle);
  });
  MapReader bounds = m.child("bounds");
  map.bounds_min = bounds.vec2("min");
  map.bounds_max = bounds.vec2("max");
  bounds.finish();
  if (!(map.bounds_max.x() > map.bounds_min.x() && map.bounds_max.y() > map.bounds_min.y()))
    m.source().fail(m.node("bounds"), m.key_path("bounds"), "max must exceed min");
  map.grid_resolution = m.positive("grid_resolution", map.grid_resolution);
  const Vec2 extent = map.bounds_max - map.bounds_min;
  const double cells = std::ceil(extent.x() / map.grid_resolution) * std::ceil(extent.y() / map.grid_resolution);
  if (!(cells <= kMaxGridCells))
    m.source().fail(m.node("grid_resolution"), m.key_path("grid_resolution"),
                    "map.bounds at this resolution make " + shown_number(cells) + " grid cells, more than the limit of " +
                        shown_number(kMaxGridCells),
                    shown_number(map.grid_resolution));
  m.finish();
}

void read_robot(MapReader r, RobotSpec& robot) {
  const YAML::Node start = r.required("start");
  if (!start.IsSequence() || start.size() != 3) r.source().fail(start, r.key_path("start"), "expected [x, y, theta]");
  robot.start = {r.to_number(start[0], "robot.start.0"), r.to_number(start[1], "robot.start.1"),
                 r.to_number(start[2], "robot.start.2")};
  std::vector<ParamValue> values = flatten_params(r.mapping(), r.path());
  std::erase_if(values, [](const ParamValue& v) { return v.key.starts_with("robot.start"); });
  ParamReader reader(r.source().file, values, r.path());
  robot.serialize(reader);
  reader.finish();
}

void read_lidar(MapReader l, LidarSpec& lidar) {
  lidar.fov_deg = l.positive("fov_deg", lidar.fov_deg);
  if (lidar.fov_deg > 360.0) l.source().fail(l.node("fov_deg"), l.key_path("fov_deg"), "must be at most 360");
  lidar.increment_deg = l.positive("increment_deg", lidar.increment_deg);
  const double beams = lidar.fov_deg / lidar.increment_deg + 1.0;
  if (!(beams <= kMaxBeams))
    l.source().fail(l.node("increment_deg"), l.key_path("increment_deg"),
                    "lidar.fov_deg / increment_deg + 1 is " + shown_number(beams) + " beams, more than the limit of " +
                        shown_number(kMaxBeams),
                    shown_number(lidar.increment_deg));
  lidar.range_min = l.non_negative("range_min", lidar.range_min);
  lidar.range_max = l.positive("range_max", lidar.range_max);
  if (!(lidar.range_max > lidar.range_min)) l.source().fail(l.node("range_max"), l.key_path("range_max"), "must exceed range_min");
  lidar.rate_hz = l.within("rate_hz", lidar.rate_hz, 1e-3, kMaxPhysicsRateHz);
  lidar.noise_sigma = l.non_negative("noise_sigma", lidar.noise_sigma);
  lidar.dropout_prob = l.non_negative("dropout_prob", lidar.dropout_prob);
  if (lidar.dropout_prob >= 1.0) l.source().fail(l.node("dropout_prob"), l.key_path("dropout_prob"), "must be below 1");
  l.finish();
}

void read_randomization(MapReader r, RandomizationSpec& rnd) {
  rnd.start_xy = r.non_negative("start_xy", rnd.start_xy);
  rnd.start_theta = r.non_negative("start_theta", rnd.start_theta);
  rnd.lateral_offset = r.non_negative("lateral_offset", rnd.lateral_offset);
  rnd.timing_offset_s = r.non_negative("timing_offset_s", rnd.timing_offset_s);
  rnd.keep_clear = r.non_negative("keep_clear", rnd.keep_clear);
  rnd.min_gap = r.non_negative("min_gap", rnd.min_gap);
  rnd.max_attempts = r.integer_within("max_attempts", rnd.max_attempts, 1, kMaxSpawnAttempts);
  r.each("spawn", [&](MapReader& s) {
    SpawnRegionSpec region;
    region.name = s.text("name", "area" + std::to_string(rnd.spawn.size()));
    region.min = s.vec2("min");
    region.max = s.vec2("max");
    if (!(region.max.x() >= region.min.x() && region.max.y() >= region.min.y()))
      s.source().fail(s.node("max"), s.key_path("max"), "must not be below min");
    region.count = s.integer_within("count", 0, 0, kMaxSpawnCount);
    region.circle_fraction = s.non_negative("circle_fraction", region.circle_fraction);
    if (region.circle_fraction > 1.0) s.source().fail(s.node("circle_fraction"), s.key_path("circle_fraction"), "must be at most 1");
    for (const char* key : {"radius", "side"}) {
      Vec2& range = std::string(key) == "radius" ? region.radius_range : region.side_range;
      range = s.vec2(key, range);
      if (!(range.x() > 0.0 && range.y() >= range.x())) s.source().fail(s.node(key), s.key_path(key), "expected [lo, hi] with 0 < lo <= hi");
    }
    rnd.spawn.push_back(region);
  });
  r.finish();
}

/// Applies one "a.b.0.c=value" override to the tree. Missing map keys are created (the
/// strict reader then rejects them if the schema does not know them); bad indices fail here.
void apply_override(const Source& src, YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(describe_input_error(src.file, 0, "", "--set expects key=value", assignment));
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(describe_input_error(src.file, 0, key, "--set value is not valid YAML", assignment.substr(eq + 1)));
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node cur = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (p.empty()) throw InputError(describe_input_error(src.file, 0, key, "--set key has an empty component", assignment));
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        std::size_t used = 0;
        idx = std::stoul(p, &used);
        if (used != p.size()) throw std::invalid_argument(p);
      } catch (const std::exception&) {
        throw InputError(describe_input_error(src.file, line_of(cur), key, "--set: '" + p + "' is not a list index", assignment));
      }
      if (idx >= cur.size())
        throw InputError(describe_input_error(src.file, line_of(cur), key,
                                              "--set: index " + p + " out of range (list has " + std::to_string(cur.size()) + ")", assignment));
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (last) {
        cur[p] = value;
        return;
      }
      if (!cur[p].IsDefined() || cur[p].IsNull()) cur[p] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[p];
      cur.reset(next);
    } else {
      throw InputError(describe_input_error(src.file, line_of(cur), key, "--set: '" + p + "' goes below a scalar", assignment));
    }
  }
}

/// The bounds of core/limits.hpp that concern the scenario as a whole.
void check_scenario_limits(const Source& src, const Scenario& s) {
  std::size_t points = s.goals.points.size();
  for (const auto& wall : s.map.walls) points += wall.size();
  for (const auto& o : s.obstacles) points += o.route.points.size();
  for (const auto& p : s.people) points += p.route.points.size();
  if (points > kMaxScenarioVertices)
    throw InputError(describe_input_error(src.file, 0, "", "the scenario has " + std::to_string(points) +
                                          " [x, y] points (walls, paths, routes, goals), more than the limit of " +
                                          std::to_string(kMaxScenarioVertices)));
  if (s.ticks_per_control() < 1)
    throw InputError(describe_input_error(src.file, 0, "lidar.rate_hz", "must not exceed physics.rate_hz",
                                          shown_number(s.lidar.rate_hz)));
}

void check_start_and_goals(const Source& src, const YAML::Node& root, const Scenario& s) {
  const Vec2 start(s.robot.start.x, s.robot.start.y);
  const YAML::Node start_node = root["robot"]["start"];
  const double wall_gap = distance_to_map(start, s.map);
  if (wall_gap < s.robot.radius)
    src.fail(start_node, "robot.start", "start is inside a wall or static obstacle (clearance " +
                                            std::to_string(wall_gap - s.robot.radius) + " m)");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& o = s.obstacles[i];
    const double r = o.shape == ObstacleShape::cylinder ? o.radius : 0.5 * o.size.norm();
    if ((start - o.route.points.front()).norm() < s.robot.radius + r)
      src.fail(start_node, "robot.start", "start overlaps moving obstacle " + std::to_string(i));
  }
  for (std::size_t i = 0; i < s.people.size(); ++i)
    if ((start - s.people[i].route.points.front()).norm() < s.robot.radius + person_extent(s.people[i]))
      src.fail(start_node, "robot.start", "start overlaps person " + std::to_string(i));
  const YAML::Node pts = root["goals"]["points"];
  for (std::size_t i = 0; i < s.goals.points.size(); ++i) {
    const Vec2& g = s.goals.points[i];
    const std::string key = "goals.points." + std::to_string(i);
    if (g.x() < s.map.bounds_min.x() || g.y() < s.map.bounds_min.y() || g.x() > s.map.bounds_max.x() || g.y() > s.map.bounds_max.y())
      src.fail(pts[i], key, "goal is outside map.bounds");
    if (distance_to_map(g, s.map) < s.robot.radius) src.fail(pts[i], key, "goal is inside a wall or static obstacle");
  }
  if (start.x() < s.map.bounds_min.x() || start.y() < s.map.bounds_min.y() || start.x() > s.map.bounds_max.x() ||
      start.y() > s.map.bounds_max.y())
    src.fail(start_node, "robot.start", "start is outside map.bounds");
}

Scenario read_scenario(const Source& src, const YAML::Node& root) {
  Scenario s;
  MapReader top(src, root, "");
  read_map(top.child("map"), s.map);
  read_robot(top.child("robot"), s.robot);
  {
    MapReader g = top.child("goals");
    s.goals.points = g.points("points", 1);
    s.goals.tolerance = g.positive("tolerance", s.goals.tolerance);
    g.finish();
  }
  s.time_limit_s = top.positive("time_limit_s", s.time_limit_s);
  if (top.has("lidar")) read_lidar(top.child("lidar"), s.lidar);
  if (top.has("physics")) {
    MapReader p = top.child("physics");
    s.physics.rate_hz = p.within("rate_hz", s.physics.rate_hz, 1e-3, kMaxPhysicsRateHz);
    s.physics.velocity_iterations = p.integer_within("velocity_iterations", s.physics.velocity_iterations, 1, kMaxSolverIterations);
    s.physics.position_iterations = p.integer_within("position_iterations", s.physics.position_iterations, 1, kMaxSolverIterations);
    const double ratio = s.physics.rate_hz / s.lidar.rate_hz;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0)
      src.fail(p.node("rate_hz"), "physics.rate_hz", "must be a whole multiple of lidar.rate_hz");
    p.finish();
  }
  top.each("obstacles", [&](MapReader& o) {
    MovingObstacleSpec ob;
    ob.shape = o.word("shape", "cylinder", {"cylinder", "box"}) == "box" ? ObstacleShape::box : ObstacleShape::cylinder;
    ob.radius = o.positive("radius", ob.radius);
    ob.size = o.vec2("size", ob.size);
    if (!(ob.size.x() > 0.0 && ob.size.y() > 0.0)) o.source().fail(o.node("size"), o.key_path("size"), "sides must be positive");
    ob.route = read_route(o, "path", 0.8);
    s.obstacles.push_back(ob);
  });
  top.each("people", [&](MapReader& p) {
    PersonSpec person;
    person.model = p.word("model", "legs", {"legs", "cylinder"}) == "cylinder" ? PersonModel::cylinder : PersonModel::legs;
    person.route = read_route(p, "route", 0.5);
    person.leg_radius = p.positive("leg_radius", person.leg_radius);
    person.leg_spacing = p.non_negative("leg_spacing", person.leg_spacing);
    person.step_time = p.positive("step_time", person.step_time);
    person.body_radius = p.positive("body_radius", person.body_radius);
    person.heading = p.number("heading", person.heading);
    person.behaviour = p.word("behaviour", "scripted", {"scripted", "social_force"}) == "social_force"
                           ? PersonBehaviour::social_force
                           : PersonBehaviour::scripted;
    person.robot_awareness = p.non_negative("robot_awareness", person.robot_awareness);
    if (person.behaviour == PersonBehaviour::social_force && person.route.motion.profile != MotionProfile::constant)
      p.source().fail(p.node("motion")["profile"], p.key_path("motion.profile"),
                      "social_force people steer themselves; only the constant profile applies");
    s.people.push_back(person);
  });
  if (top.has("randomization")) read_randomization(top.child("randomization"), s.randomization);
  if (top.has("delays")) read_visited(top.child("delays"), s.delays);
  if (top.has("social_force")) read_visited(top.child("social_force"), s.social_force);
  for (const char* block : {"tracker", "planner"})
    if (top.has(block)) std::ranges::move(flatten_params(top.node(block), block), std::back_inserter(s.params));
  if (top.has("experiment")) {
    s.experiment = YAML::Clone(top.node("experiment"));
    s.experiment_line = top.key_line("experiment");
  }
  top.finish();
  check_scenario_limits(src, s);
  check_start_and_goals(src, root, s);
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides) {
  const Source src{file.string()};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(describe_input_error(src.file, e.mark.line + 1, "", "YAML syntax error: " + e.msg));
  }
  if (!root.IsMap()) throw InputError(describe_input_error(src.file, 0, "", "expected a mapping at the top level"));
  for (const auto& o : overrides) apply_override(src, root, o);
  check_yaml_bounds(root, src.file);
  Scenario s = read_scenario(src, root);
  s.file = file;
  return s;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return parse_scenario(read_file_bounded(file, kMaxDocumentBytes), file, overrides);
}

}  // namespace sidestep::sim
