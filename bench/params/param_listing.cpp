#include "bench/params/param_listing.hpp"

#include <sstream>

#include "core/input_error.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

namespace {

std::vector<FieldInfo> all_fields(const ParamSet& set) {
  std::vector<FieldInfo> out = scenario_fields(sim::Scenario{});
  for (FieldInfo& f : field_list(set)) out.push_back(std::move(f));
  return out;
}

std::string allowed(const FieldInfo& f) {
  if (!f.names.empty()) {
    std::string s;
    for (const auto& n : f.names) s += (s.empty() ? "" : " \\| ") + n;
    return s;
  }
  return f.type == "boolean" ? "true \\| false" : f.range;
}

/// `text` with its pipes escaped for a markdown table cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string default_text(const ListedField& l) {
  FieldInfo d = l.field;
  d.value = l.default_value;
  return value_text(d);
}

std::string markdown(const std::string& preset, const std::vector<ListedField>& fields) {
  std::ostringstream out;
  out << "# Parameters\n\n"
      << "Made by `build/sidestep params --preset " << preset << " --format md > docs/parameters.md`; regenerate, do not edit.\n\n"
      << "Every field of a scenario's `robot:`, `delays:`, `social_force:`, `tracker:` and `planner:`\n"
      << "blocks (a mover's `motion:` block: `sidestep schema`). Tracker and planner values, later wins:\n"
      << "the stack's preset (`proposed`, `baseline`, `direct`:\n"
      << "experiments; `proposed-paper`: paper), then the scenario's `tracker:`/`planner:` blocks, then\n"
      << "`--set KEY=VALUE` and an experiment's sweep (both edit the scenario before it is read). The\n"
      << "`robot:` block is the one copy of the robot's limits; the planner takes them from it.\n"
      << "`sidestep params --format yaml` writes the same list as a scenario fragment.\n\n"
      << "Presets:\n";
  for (const Preset& p : presets()) out << "- `" << p.name << "`: " << p.summary << "\n";
  out << "\nValues in bold differ from the default (a default-constructed struct).\n\n";
  out << "| key | value (" << preset << ") | default | unit | allowed | source |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const ListedField& l : fields) {
    const FieldInfo& f = l.field;
    const std::string value = value_text(f), def = default_text(l);
    out << "| `" << f.key << "` | " << (value == def ? value : "**" + value + "**") << " | " << def << " | "
        << f.unit << " | " << allowed(f) << " | " << cell(f.source) << " |\n";
  }
  return out.str();
}

std::string yaml(const std::string& preset, const std::vector<ListedField>& fields) {
  std::ostringstream out;
  out << "# sidestep params --preset " << preset << " --format yaml: a scenario fragment\n";
  std::vector<std::string> open;  // the group path written so far
  for (const ListedField& l : fields) {
    std::vector<std::string> parts;
    std::stringstream ss(l.field.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out << std::string(2 * i, ' ') << parts[i] << ":\n";
      open.push_back(parts[i]);
    }
    out << std::string(2 * open.size(), ' ') << parts.back() << ": " << value_text(l.field) << "  # "
        << (l.field.unit.empty() ? "" : "[" + l.field.unit + "] ") << "default " << default_text(l) << "; "
        << l.field.source << "\n";
  }
  return out.str();
}

nlohmann::ordered_json json_listing(const std::string& preset, const std::vector<ListedField>& fields) {
  nlohmann::ordered_json j;
  j["preset"] = preset;
  j["fields"] = nlohmann::ordered_json::array();
  for (const ListedField& l : fields) {
    nlohmann::ordered_json f;
    f["key"] = l.field.key;
    f["type"] = l.field.type;
    f["value"] = l.field.value;
    f["default"] = l.default_value;
    f["unit"] = l.field.unit;
    if (!l.field.range.empty()) f["range"] = l.field.range;
    if (!l.field.names.empty()) f["names"] = l.field.names;
    f["source"] = l.field.source;
    j["fields"].push_back(f);
  }
  return j;
}

}  // namespace

std::vector<FieldInfo> scenario_fields(const sim::Scenario& scenario) {
  std::vector<FieldInfo> out = field_list(scenario.robot, "robot");
  for (FieldInfo& f : field_list(scenario.delays, "delays")) out.push_back(std::move(f));
  for (FieldInfo& f : field_list(scenario.social_force, "social_force")) out.push_back(std::move(f));
  return out;
}

std::vector<ListedField> listed_fields(const std::string& preset) {
  const std::vector<FieldInfo> values = all_fields(preset_params(preset, "--preset"));
  const std::vector<FieldInfo> defaults = all_fields(ParamSet{});
  std::vector<ListedField> out;
  for (std::size_t i = 0; i < values.size(); ++i) out.push_back({values[i], defaults[i].value});
  return out;
}

std::string params_listing(const std::string& preset, const std::string& format) {
  const std::vector<ListedField> fields = listed_fields(preset);
  if (format == "md") return markdown(preset, fields);
  if (format == "yaml") return yaml(preset, fields);
  if (format == "json") return json_listing(preset, fields).dump(2) + "\n";
  throw InputError(describe_input_error("command line", 0, "--format", "expected md, yaml or json", format));
}

nlohmann::ordered_json params_to_json(const std::vector<FieldInfo>& fields) {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();
  for (const FieldInfo& f : fields) {
    nlohmann::ordered_json* at = &root;
    std::stringstream ss(f.key);
    std::vector<std::string> parts;
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) at = &(*at)[parts[i]];
    (*at)[parts.back()] = f.value;
  }
  return root;
}

}  // namespace sidestep::bench
