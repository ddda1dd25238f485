// Parameters as data: every visited field is settable through --set and read back, bad
// values are rejected naming file, line, key and value, the presets are what the stacks
// used before they became data, and every declared field is visited.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "bench/params/field_list.hpp"
#include "bench/params/param_listing.hpp"
#include "bench/params/param_set.hpp"
#include "bench/trial/stack.hpp"
#include "bench/trial/stack_context.hpp"
#include "core/input_error.hpp"
#include "tests/sim/scenario_text.hpp"

using namespace sidestep;
using bench::FieldInfo;

namespace {

/// The scenario's blocks (robot, delays, social_force), tracker and planner (resolved over
/// `preset`) as one list.
std::vector<FieldInfo> effective_fields(const sim::Scenario& s, const std::string& preset = "experiments") {
  std::vector<FieldInfo> out = bench::scenario_fields(s);
  for (FieldInfo& f : bench::field_list(bench::resolve_params(preset, s.params, s.file.string())))
    out.push_back(std::move(f));
  return out;
}

const FieldInfo& find(const std::vector<FieldInfo>& fields, const std::string& key) {
  for (const FieldInfo& f : fields)
    if (f.key == key) return f;
  FAIL("no field " << key);
  throw;
}

/// A valid value of `f` other than its current one, as --set text.
std::string other_value(const FieldInfo& f) {
  if (f.type == "boolean") return f.value.get<bool>() ? "false" : "true";
  if (f.type == "enum") {
    for (const auto& n : f.names)
      if (n != f.value.get<std::string>()) return n;
  }
  const sim::Interval range = sim::parse_interval(f.range);
  const double d = f.value.get<double>();
  const double finite_hi = std::isfinite(range.hi) ? range.hi : d + 10.0;
  // Halving first: it keeps physics.rate_hz a whole multiple of lidar.rate_hz (100 -> 50, 10 -> 5).
  const double candidates[] = {d * 0.5, d + 1.0, d - 1.0, 0.5 * (std::max(range.lo, -10.0) + finite_hi)};
  for (double c : candidates) {
    if (f.type == "integer") c = std::round(c);
    if (c != d && range.contains(c)) {
      FieldInfo out = f;
      out.value = c;
      if (f.type == "integer") out.value = static_cast<long>(c);
      return bench::value_text(out);
    }
  }
  FAIL("no other valid value for " << f.key);
  throw;
}

std::string error_of(const std::vector<std::string>& lines, const std::vector<std::string>& sets) {
  try {
    const sim::Scenario s = testing::scenario_from(lines, sets);
    bench::resolve_params("experiments", s.params, s.file.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("params: every field round-trips through --set") {
  const sim::Scenario base = testing::scenario_from(testing::base_scenario_lines());
  const std::vector<FieldInfo> fields = effective_fields(base);
  REQUIRE(fields.size() > 130);  // 14 robot, 5 delays, 13 social_force, 7 lidar, 3 physics, 46 tracker, 64 planner
  for (const FieldInfo& f : fields) {
    const std::string text = other_value(f);
    const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines(), {f.key + "=" + text});
    const std::vector<FieldInfo> after = effective_fields(s);
    INFO(f.key << "=" << text);
    CHECK(bench::value_text(find(after, f.key)) == text);
    for (const FieldInfo& g : after)  // nothing else moved
      if (g.key != f.key) CHECK(g.value == find(fields, g.key).value);
  }
}

TEST_CASE("params: a scenario's tracker: and planner: blocks override the preset") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("tracker:");                                   // 13
  lines.push_back("  classification: {safety_margin: 0.2}");    // 14
  lines.push_back("planner:");                                   // 15
  lines.push_back("  teb: {min_obstacle_dist: 0.3}");            // 16
  const sim::Scenario s = testing::scenario_from(lines);
  const bench::ParamSet p = bench::resolve_params("experiments", s.params, "test.yaml");
  CHECK(p.tracker.classification.safety_margin == 0.2);  // the block wins over the preset's 0.1
  CHECK(p.tracker.classification.circle_variant == tracker::CircleVariant::least_squares);  // the preset's
  CHECK(p.planner.teb.min_obstacle_dist == 0.3);
  // --set replaces the block's value (it edits the tree the block is read from).
  const sim::Scenario s2 = testing::scenario_from(lines, {"tracker.classification.safety_margin=0.05"});
  CHECK(bench::resolve_params("experiments", s2.params, "test.yaml").tracker.classification.safety_margin == 0.05);
}

TEST_CASE("params: unknown key, wrong type and out of range name file, line, key and value") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("planner:");                    // 13
  lines.push_back("  teb:");                      // 14
  lines.push_back("    min_obstacle_dist: 0.3");  // 15
  const auto with = [&](const std::string& line15) {
    auto l = lines;
    l[14] = line15;
    return l;
  };
  const std::string unknown = error_of(with("    min_obstacle_dst: 0.3"), {});
  CHECK_THAT(unknown, Catch::Contains("test.yaml:15:"));
  CHECK_THAT(unknown, Catch::Contains("planner.teb.min_obstacle_dst"));
  CHECK_THAT(unknown, Catch::Contains("unknown key"));
  const std::string type = error_of(with("    min_obstacle_dist: far"), {});
  CHECK_THAT(type, Catch::Contains("test.yaml:15:"));
  CHECK_THAT(type, Catch::Contains("expected a number"));
  CHECK_THAT(type, Catch::Contains("value 'far'"));
  const std::string range = error_of(with("    min_obstacle_dist: -0.3"), {});
  CHECK_THAT(range, Catch::Contains("must not be negative"));
  CHECK_THAT(error_of(lines, {"tracker.background.min_fraction=1.5"}), Catch::Contains("out of range [0, 1]"));
  CHECK_THAT(range, Catch::Contains("value '-0.3'"));
  const std::string integer = error_of(with("    max_samples: 2.5"), {});
  CHECK_THAT(integer, Catch::Contains("planner.teb.max_samples"));
  CHECK_THAT(integer, Catch::Contains("expected an integer"));
  const std::string word = error_of(lines, {"tracker.classification.circle_variant=fit"});
  CHECK_THAT(word, Catch::Contains("expected one of chord_midpoint|least_squares"));
  CHECK_THAT(word, Catch::Contains("command line"));
  CHECK_THAT(error_of(lines, {"tracker.kalman.accel_std=.nan"}), Catch::Contains("finite"));
  CHECK_THAT(error_of(lines, {"planner.robot.max_v=1"}), Catch::Contains("unknown key"));  // robot: is the one copy
  CHECK_THAT(error_of(lines, {"robot.max_vv=1"}), Catch::Contains("robot.max_vv"));
  CHECK(error_of(lines, {"planner.teb.narrow_passage_min_dist=false"}) == "no error");
}

TEST_CASE("params: the experiments preset is the paper defaults with sixteen tracker variants and the delay estimate") {
  const std::vector<FieldInfo> paper = bench::field_list(bench::preset_params("paper"));
  const std::vector<FieldInfo> defaults = bench::field_list(bench::ParamSet{});
  const std::vector<FieldInfo> experiments = bench::field_list(bench::preset_params("experiments"));
  std::set<std::string> changed;
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    CHECK(paper[i].value == defaults[i].value);  // paper = the struct defaults
    if (experiments[i].value != defaults[i].value) changed.insert(experiments[i].key);
  }
  CHECK(changed == std::set<std::string>{"tracker.segmentation.variant", "tracker.classification.circle_rule",
                                         "tracker.classification.circle_merge_distance", "tracker.association.gate",
                                         "tracker.kalman.accel_std", "tracker.classification.split_criterion",
                                         "tracker.classification.circle_variant",
                                         "tracker.classification.safety_margin", "tracker.motion_evidence.variant",
                                         "tracker.management.deletion_time", "tracker.preprocess.median_mode",
                                         "tracker.management.dynamic_speed", "tracker.management.static_speed",
                                         "tracker.association.maneuver_recovery", "tracker.kalman.maneuver_nis",
                                         "tracker.classification.static_shape", "planner.delay_estimate.enabled"});
  const tracker::TrackerParams e = bench::preset_params("experiments").tracker;
  CHECK(e.classification.circle_merge_distance == 0.6);
  CHECK(e.preprocess.median_mode == tracker::MedianMode::spatial);
  CHECK(e.classification.safety_margin == 0.1);
  CHECK(e.kalman.accel_std == 0.5);
  CHECK(bench::preset_params("experiments").planner.delay_estimate.enabled);
  CHECK_THROWS_AS(bench::preset_params("fast"), InputError);
}

TEST_CASE("params: the stacks take their presets, and the robot's limits from robot:") {
  const bench::StackRegistry r = bench::builtin_stacks();
  CHECK(r.preset("proposed") == "experiments");
  CHECK(r.preset("proposed-paper") == "paper");
  CHECK(r.preset("baseline") == "experiments");
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines(), {"robot.max_v=0.5"});
  const bench::StackContext ctx = bench::make_stack_context(s, "paper", nullptr, 0.1);
  CHECK(ctx.robot.max_v == 0.5);
  CHECK(ctx.planner.robot.max_v == 0.5);
  CHECK(ctx.planner.global.inflation_radius == s.robot.radius);
  // planner::RobotLimits' library defaults are the scenario robot's defaults.
  const planner::RobotLimits lib;
  const planner::RobotLimits from_spec = bench::robot_limits(sim::RobotSpec{});
  CHECK(lib.radius == from_spec.radius);
  CHECK(lib.max_v == from_spec.max_v);
  CHECK(lib.max_v_backwards == from_spec.max_v_backwards);
  CHECK(lib.max_omega == from_spec.max_omega);
  CHECK(lib.acc_v == from_spec.acc_v);
  CHECK(lib.acc_omega == from_spec.acc_omega);
}

TEST_CASE("params: every declared field of the params structs is visited") {
  // A field declared `type name = default;` in a params header without an a.field line would
  // be neither settable nor listed. The exceptions are set by the trial (see their comments).
  const std::set<std::string> derived{"inflation_radius", "control_period"};
  std::set<std::string> visited;
  for (const FieldInfo& f : bench::field_list(bench::ParamSet{})) visited.insert(f.key.substr(f.key.rfind('.') + 1));
  for (const FieldInfo& f : bench::field_list(planner::RobotLimits{})) visited.insert(f.key);
  const std::regex decl(R"(^\s+(?:double|int|bool|[A-Z]\w+) (\w+) = )");
  for (const char* header : {"tracker/params.hpp", "planner/params.hpp"}) {
    std::ifstream in(std::string(SIDESTEP_SOURCE_DIR) + "/" + header);
    REQUIRE(in);
    int declared = 0;
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, decl)) continue;
      ++declared;
      INFO(header << ": " << m[1]);
      CHECK((visited.count(m[1]) == 1 || derived.count(m[1]) == 1));
    }
    CHECK(declared > 30);
  }
}

TEST_CASE("params: the listing names every field with value, default, unit and source") {
  const std::string md = bench::params_listing("experiments", "md");
  for (const bench::ListedField& l : bench::listed_fields("experiments")) {
    INFO(l.field.key);
    CHECK(md.find("| `" + l.field.key + "` |") != std::string::npos);
    CHECK(!l.field.source.empty());
  }
  // A changed value is bold, its default beside it: "| **0.1** | 0.25 |".
  CHECK(md.find("| `tracker.classification.safety_margin` | **0.1** | 0.25 | m |") != std::string::npos);
  // The YAML listing is a scenario fragment the strict reader accepts as it stands.
  auto lines = testing::base_scenario_lines();
  lines.erase(lines.begin() + 4, lines.begin() + 7);  // robot: comes from the listing
  std::stringstream yaml(bench::params_listing("experiments", "yaml"));
  for (std::string l; std::getline(yaml, l);)
    if (l.rfind("robot:", 0) == 0) {
      lines.push_back(l);
      lines.push_back("  start: [0, 0, 0]");
    } else if (l[0] != '#') {
      lines.push_back(l);
    }
  const sim::Scenario s = testing::scenario_from(lines);
  const std::vector<FieldInfo> round = effective_fields(s, "paper");
  const std::vector<FieldInfo> want = effective_fields(testing::scenario_from(testing::base_scenario_lines()));
  for (std::size_t i = 0; i < want.size(); ++i) CHECK(round[i].value == want[i].value);
  CHECK_THROWS_AS(bench::params_listing("experiments", "xml"), InputError);
}

TEST_CASE("params: docs/parameters.md is the current listing") {
  // Regenerate with: build/sidestep params --preset experiments --format md > docs/parameters.md
  std::ifstream in(std::string(SIDESTEP_SOURCE_DIR) + "/docs/parameters.md");
  REQUIRE(in);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(file == bench::params_listing("experiments", "md"));
}

TEST_CASE("params: with_tracker_sets (sidestep track --set) sets tracker fields only") {
  const tracker::TrackerParams p =
      bench::with_tracker_sets(bench::preset_params("paper").tracker,
                               {"tracker.kalman.accel_std=0.8", "tracker.preprocess.median_mode=causal"});
  CHECK(p.kalman.accel_std == 0.8);
  CHECK(p.preprocess.median_mode == tracker::MedianMode::causal);
  CHECK(p.classification.safety_margin == 0.25);  // untouched: the paper preset's
  CHECK_THROWS_WITH(bench::with_tracker_sets({}, {"planner.teb.dt_ref=0.2"}), Catch::Contains("tracker.KEY=VALUE"));
  CHECK_THROWS_WITH(bench::with_tracker_sets({}, {"tracker.kalman.acel_std=1"}), Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(bench::with_tracker_sets({}, {"tracker.kalman.accel_std=0"}), Catch::Contains("must be positive"));
}
