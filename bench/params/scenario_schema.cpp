// The scenario schema. Visitor-generated: robot (but start), delays, social_force, lidar, physics, motion,
// tracker, planner. Table: the rest,
// mirroring sim/scenario.cpp's reader key by key (its defaults and checks).
#include "bench/params/scenario_schema.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "bench/params/field_list.hpp"
#include "bench/params/param_listing.hpp"
#include "bench/params/param_set.hpp"
#include "sim/param_reader.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

namespace {

using json = nlohmann::ordered_json;

/// A number in `range` (interval text, as the visitors write it).
json number(const std::string& range, const std::string& description, const char* type = "number") {
  json j{{"type", type}, {"description", description}};
  const sim::Interval r = sim::parse_interval(range);
  if (std::isfinite(r.lo)) j[r.lo_open ? "exclusiveMinimum" : "minimum"] = r.lo;
  if (std::isfinite(r.hi)) j[r.hi_open ? "exclusiveMaximum" : "maximum"] = r.hi;
  return j;
}
json integer(const std::string& range, const std::string& description) { return number(range, description, "integer"); }
json word(const std::vector<std::string>& names, const std::string& description) {
  return {{"type", "string"}, {"enum", names}, {"description", description}};
}
json text(const std::string& description) { return {{"type", "string"}, {"description", description}}; }
json list_of(json item, std::size_t min_items, const std::string& description) {
  return {{"type", "array"}, {"items", std::move(item)}, {"minItems", min_items}, {"description", description}};
}
json tuple(std::size_t n, const std::string& description) {
  return {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", n}, {"maxItems", n}, {"description", description}};
}
json vec2(const std::string& description) { return tuple(2, description); }
/// A mapping that allows exactly `properties`.
json object(json properties, std::vector<std::string> required = {}, const std::string& description = "") {
  json j{{"type", "object"}, {"properties", std::move(properties)}, {"additionalProperties", false}};
  if (!required.empty()) j["required"] = required;
  if (!description.empty()) j["description"] = description;
  return j;
}

json field_schema(const FieldInfo& f) {
  std::string description;  // appends only: GCC 12 warns falsely (-Wrestrict) on operator+ here
  if (!f.unit.empty()) description.append("[").append(f.unit).append("] ");
  description.append(f.source);
  json j = f.type == "enum"      ? word(f.names, description)
           : f.type == "boolean" ? json{{"type", "boolean"}, {"description", description}}
                                 : number(f.range, description, f.type == "integer" ? "integer" : "number");
  j["default"] = f.value;
  return j;
}

/// Nested objects from the visited fields under `prefix` (e.g. "tracker").
json visited_block(const std::vector<FieldInfo>& fields, const std::string& prefix, const std::string& description) {
  json root = object(json::object(), {}, description);
  for (const FieldInfo& f : fields) {
    if (f.key.compare(0, prefix.size() + 1, prefix + ".") != 0) continue;
    json* at = &root;
    std::string rest = f.key.substr(prefix.size() + 1);
    for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      json& props = (*at)["properties"];
      const std::string part = rest.substr(0, dot);
      if (!props.contains(part)) props[part] = object(json::object());
      at = &props[part];
      rest = rest.substr(dot + 1);
    }
    (*at)["properties"][rest] = field_schema(f);
  }
  return root;
}

json route_properties(const char* points_key, const std::string& speed) {
  return {{"motion", visited_block(field_list(sim::MotionSpec{}, "motion"), "motion", "how the mover walks its route")},
          {points_key, list_of(vec2("[m] waypoint"), 1, "[m] waypoints; one point = standing still")},
          {"speed", number("[0, inf)", std::string("[m/s] default ").append(speed))},
          {"at_end", word({"stop", "loop"}, "after the last waypoint: stay, or drive back to the first")},
          {"start_delay_s", number("[0, inf)", "[s] after t = 0 (or after the trigger)")},
          {"trigger_distance", number("[0, inf)", "[m] start when the robot is this close; 0 = off")}};
}

json with(json a, const json& b) {
  for (const auto& [k, v] : b.items()) a[k] = v;
  return a;
}

json map_block() {
  return object({{"walls", list_of(list_of(vec2("[m] point"), 2, "open polyline"), 0, "[m] zero-thickness polylines")},
                 {"boxes", list_of(object({{"center", vec2("[m]")},
                                           {"size", vec2("[m] full sides, positive")},
                                           {"angle", number("", "[rad] CCW rotation")}},
                                          {"center", "size"}),
                                   0, "filled rectangles")},
                 {"circles", list_of(object({{"center", vec2("[m]")}, {"radius", number("(0, inf)", "[m], default 0.5")}},
                                            {"center"}),
                                     0, "filled discs")},
                 {"bounds", object({{"min", vec2("[m]")}, {"max", vec2("[m] above min")}}, {"min", "max"},
                                   "extent of the grid and of valid goals")},
                 {"grid_resolution", number("(0, inf)", "[m] occupancy grid cell side, default 0.05")}},
                {"bounds"}, "the KNOWN static map");
}

json robot_block(const std::vector<FieldInfo>& fields) {
  json robot = visited_block(fields, "robot", "Turtlebot-2 (Kobuki)");
  robot["properties"]["start"] = tuple(3, "[m, m, rad] x, y, theta");
  robot["required"] = {"start"};
  return robot;
}

json obstacle_item() {
  return object(with(route_properties("path", "0.8"),
                     {{"shape", word({"cylinder", "box"}, "default cylinder")},
                      {"radius", number("(0, inf)", "[m] cylinder, default 0.3")},
                      {"size", vec2("[m] box, aligned with the direction of travel, default [0.5, 0.5]")}}),
                {"path"});
}

json person_item() {
  return object(with(route_properties("route", "0.5"),
                     {{"model", word({"legs", "cylinder"}, "default legs")},
                      {"leg_radius", number("(0, inf)", "[m] default 0.06")},
                      {"leg_spacing", number("[0, inf)", "[m] lateral leg centre distance, default 0.2")},
                      {"step_time", number("(0, inf)", "[s] one step, default 0.6 (arena-rosnav)")},
                      {"body_radius", number("(0, inf)", "[m] cylinder model and metric radius, default 0.25")},
                      {"heading", number("", "[rad] facing direction while standing, default 0")},
                      {"behaviour", word({"scripted", "social_force"}, "walks its route blind, or reacts (social_force:)")},
                      {"robot_awareness", number("[0, inf)", "[-] social_force: scales the robot's repulsion, default 1")}}),
                {"route"});
}

json randomization_block() {
  const json spawn = object({{"name", text("region name")},
                             {"min", vec2("[m] centres drawn uniformly in [min, max]")},
                             {"max", vec2("[m] not below min")},
                             {"count", integer("[0, inf)", "spawned shapes")},
                             {"circle_fraction", number("[0, 1]", "[-] probability of a circle, default 0.5")},
                             {"radius", vec2("[m] circle radius [lo, hi], 0 < lo <= hi")},
                             {"side", vec2("[m] box sides [lo, hi], 0 < lo <= hi")}},
                            {"min", "max"});
  return object({{"start_xy", number("[0, inf)", "[m] start jitter, uniform +-")},
                 {"start_theta", number("[0, inf)", "[rad] heading jitter, uniform +-")},
                 {"lateral_offset", number("[0, inf)", "[m] moving obstacles' paths shifted sideways, uniform +-")},
                 {"timing_offset_s", number("[0, inf)", "[s] added to every start delay, uniform [0, x]")},
                 {"keep_clear", number("[0, inf)", "[m] spawned shapes stay this far from start and goals, default 1")},
                 {"min_gap", number("[0, inf)", "[m] gap between spawned shapes, default 0.5")},
                 {"max_attempts", integer("", "rejection-sampling draws per shape, default 2000")},
                 {"spawn", list_of(spawn, 0, "regions of new static obstacles not in the known map")}});
}

json experiment_block() {
  const json value = {{"oneOf", json::array({json{{"type", "number"}}, text("a plain word")})}};
  const json values = {{"oneOf", json::array({list_of(value, 1, "values"), text("A:B:STEP or a comma list")})}};
  const json axis = object({{"key", text("a --set key, e.g. obstacles.0.speed or planner.teb.min_obstacle_dist")},
                            {"label", text("record column name, default the key")},
                            {"unit", text("display only")},
                            {"values", values}},
                           {"key", "values"});
  return object(
      {{"name", text("record key, default the file's stem")},
       {"scenario", text("the scene file beside this one (the file then holds only experiment:)")},
       {"trials", integer("[1, inf)", "per method per condition, default 50")},
       {"methods", list_of(text("a stack: proposed, proposed-paper, baseline, direct"), 1, "default [proposed]")},
       {"seed", integer("[0, inf)", "base seed, default 1")},
       {"sweep", {{"oneOf", json::array({axis, list_of(axis, 1, "a grid: every combination of the axes")})}}},
       {"paper", object({{"text", text("the paper's claim")},
                         {"method", text("our method the claim is about")},
                         {"success_rate", number("[0, 1]", "the paper's overall rate")},
                         {"margin", number("[0, 1]", "outperforms margin_over by")},
                         {"margin_over", text("default baseline")}})}},
      {}, "the batch study `sidestep experiment` runs");
}

}  // namespace

json scenario_schema() {
  std::vector<FieldInfo> fields = scenario_fields(sim::Scenario{});
  for (FieldInfo& f : field_list(ParamSet{})) fields.push_back(std::move(f));
  json schema = object({{"map", map_block()},
                        {"robot", robot_block(fields)},
                        {"goals", object({{"points", list_of(vec2("[m]"), 1, "[m] reached in sequence")},
                                          {"tolerance", number("(0, inf)", "[m] robot centre to goal, default 0.3")}},
                                         {"points"})},
                        {"time_limit_s", number("(0, inf)", "[s] sim time, default 60")},
                        {"lidar", visited_block(fields, "lidar", "Hokuyo UTM-30LX-like scanner")},
                        {"physics", visited_block(fields, "physics", "the fixed Box2D step")},
                        {"obstacles", list_of(obstacle_item(), 0, "rigid moving obstacles")},
                        {"people", list_of(person_item(), 0, "walking or standing people")},
                        {"randomization", randomization_block()},
                        {"delays", visited_block(fields, "delays", "scan and command delays")},
                        {"social_force", visited_block(fields, "social_force", "the social_force people's parameters")},
                        {"tracker", visited_block(fields, "tracker", "over the stack's preset (sidestep params)")},
                        {"planner", visited_block(fields, "planner", "over the stack's preset (sidestep params)")},
                        {"experiment", experiment_block()}},
                       {}, "a sidestep scenario (scenarios/*.yaml)");
  // A scene (map, robot, goals), or a study file that names its scene: experiment: only.
  json study = object({{"experiment", with(experiment_block(), {{"required", {"scenario"}}})}}, {"experiment"});
  schema["oneOf"] = json::array({json{{"required", {"map", "robot", "goals"}}}, study});
  json out{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
           {"$id", "https://sidestep.invalid/scenario.schema.json"},
           {"title", "sidestep scenario"}};
  for (const auto& [k, v] : schema.items()) out[k] = v;
  return out;
}

}  // namespace sidestep::bench
