// scenario_schema(): every file in scenarios/ validates against it, and files the strict
// reader rejects for a key or range fail it too. The validator below covers exactly the
// JSON Schema keywords scenario_schema() emits (it fails on any other).
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "bench/params/scenario_schema.hpp"

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

/// A YAML tree as JSON: scalars become integers, numbers or booleans where they read as one.
json to_json(const YAML::Node& n) {
  if (n.IsMap()) {
    json j = json::object();
    for (const auto& kv : n) j[kv.first.Scalar()] = to_json(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    json j = json::array();
    for (const auto& item : n) j.push_back(to_json(item));
    return j;
  }
  if (n.IsNull()) return nullptr;
  const std::string& s = n.Scalar();
  long i = 0;
  double d = 0.0;
  bool b = false;
  if (n.Tag() != "!" && YAML::convert<long>::decode(n, i)) return i;
  if (n.Tag() != "!" && YAML::convert<double>::decode(n, d)) return d;
  if (n.Tag() != "!" && YAML::convert<bool>::decode(n, b)) return b;
  return s;
}

/// The keywords scenario_schema() emits; the validator implements each.
const std::set<std::string> kKeywords{"$schema", "$id", "title", "description", "default", "type",
                                      "properties", "additionalProperties", "required", "items",
                                      "minItems", "maxItems", "enum", "oneOf", "minimum", "maximum",
                                      "exclusiveMinimum", "exclusiveMaximum"};

bool type_ok(const std::string& type, const json& v) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "boolean") return v.is_boolean();
  if (type == "integer") return v.is_number_integer();
  if (type == "number") return v.is_number();
  FAIL("unsupported type " << type);
  return false;
}

/// Errors of `v` against `schema`, each "path: reason".
void validate(const json& schema, const json& v, const std::string& path, std::vector<std::string>& errors) {
  for (const auto& [k, _] : schema.items()) REQUIRE(kKeywords.count(k) == 1);
  const auto fail = [&](const std::string& why) { errors.push_back(path + ": " + why); };
  if (schema.contains("oneOf")) {
    int matches = 0;
    for (const json& alt : schema["oneOf"]) {
      std::vector<std::string> e;
      validate(alt, v, path, e);
      matches += e.empty() ? 1 : 0;
    }
    if (matches != 1) fail("matches " + std::to_string(matches) + " of oneOf");
  }
  if (schema.contains("type") && !type_ok(schema["type"], v)) return fail("not a " + schema["type"].get<std::string>());
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), v) == schema["enum"].end())
    fail("not one of " + schema["enum"].dump());
  if (v.is_number()) {
    const double x = v.get<double>();
    if (schema.contains("minimum") && x < schema["minimum"].get<double>()) fail("below minimum");
    if (schema.contains("maximum") && x > schema["maximum"].get<double>()) fail("above maximum");
    if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>()) fail("not above exclusiveMinimum");
    if (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>()) fail("not below exclusiveMaximum");
  }
  if (v.is_object()) {
    for (const auto& r : schema.value("required", json::array()))
      if (!v.contains(r.get<std::string>())) fail("missing " + r.get<std::string>());
    for (const auto& [k, item] : v.items()) {
      if (schema.contains("properties") && schema["properties"].contains(k))
        validate(schema["properties"][k], item, path + "." + k, errors);
      else if (schema.value("additionalProperties", true) == false)
        fail("unknown key " + k);
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>()) fail("too few items");
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>()) fail("too many items");
    if (schema.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) validate(schema["items"], v[i], path + "." + std::to_string(i), errors);
  }
}

std::vector<std::string> errors_of(const YAML::Node& scenario) {
  std::vector<std::string> errors;
  validate(sidestep::bench::scenario_schema(), to_json(scenario), "", errors);
  return errors;
}

}  // namespace

TEST_CASE("scenario_schema: every file in scenarios/ validates") {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SIDESTEP_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    INFO(entry.path());
    CHECK(errors_of(YAML::LoadFile(entry.path().string())) == std::vector<std::string>{});
  }
  CHECK(files >= 5);
}

TEST_CASE("scenario_schema: unknown keys, wrong types and out-of-range values fail it") {
  const YAML::Node good = YAML::LoadFile(std::string(SIDESTEP_SOURCE_DIR) + "/scenarios/headon.yaml");
  const auto broken = [&](const std::string& key_path, const std::string& value) {
    YAML::Node copy = YAML::Clone(good);
    YAML::Node at = copy;
    std::stringstream ss(key_path);
    std::vector<std::string> parts;
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!at[parts[i]]) at[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = at[parts[i]];
      at.reset(next);
    }
    at[parts.back()] = YAML::Load(value);
    return errors_of(copy);
  };
  CHECK(broken("robot.max_vv", "1") == std::vector<std::string>{".robot: unknown key max_vv"});
  CHECK(broken("planner.teb.min_obstacle_dist", "-1") == std::vector<std::string>{".planner.teb.min_obstacle_dist: below minimum"});
  CHECK(broken("tracker.classification.circle_variant", "fit").size() == 1);
  CHECK(broken("lidar.fov_deg", "400") == std::vector<std::string>{".lidar.fov_deg: above maximum"});
  CHECK(broken("planner.teb.max_samples", "2.5") == std::vector<std::string>{".planner.teb.max_samples: not a integer"});
  CHECK(broken("planner.teb.min_obstacle_dist", "0.3").empty());
}
