#include "bench/experiment/experiment_grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/input_error.hpp"

namespace sidestep::bench {
namespace {

constexpr std::size_t kMaxAxisValues = 10000;

[[noreturn]] void fail(const std::string& what, const std::string& message, const std::string& value) {
  throw InputError(describe_input_error("<command line>", 0, what, message, value));
}

bool is_plain_word(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

/// A dotted --set key: non-empty components of [A-Za-z0-9_-].
bool is_dotted_key(const std::string& s) {
  if (s.empty() || s.front() == '.' || s.back() == '.' || s.find("..") != std::string::npos) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

/// The `sep`-separated items of `text`, each trimmed of surrounding spaces.
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts{std::string()};
  for (const char c : text) {
    if (c == sep) parts.emplace_back();
    else parts.back() += c;
  }
  for (std::string& p : parts) {
    const auto first = p.find_first_not_of(' ');
    p = first == std::string::npos ? std::string() : p.substr(first, p.find_last_not_of(' ') - first + 1);
  }
  return parts;
}

}  // namespace

AxisValue::AxisValue(double v) : text(format_condition_value(v)), number(v) {}

AxisValue AxisValue::word(const std::string& w) {
  AxisValue a;
  a.text = w;
  return a;
}

std::optional<AxisValue> axis_value_of(const std::string& token) {
  if (const std::optional<double> v = number_of(token))
    return std::isfinite(*v) ? std::optional<AxisValue>(AxisValue(*v)) : std::nullopt;
  if (is_plain_word(token)) return AxisValue::word(token);
  return std::nullopt;
}

std::vector<AxisValue> parse_axis_values(const std::string& text, const std::string& what) {
  std::vector<AxisValue> values;
  if (text.find(':') != std::string::npos) {
    for (const double v : parse_value_list(text, what)) values.emplace_back(v);
    return values;
  }
  if (text.find_first_not_of(' ') == std::string::npos) fail(what, "empty value list", text);
  for (const std::string& token : split(text, ',')) {
    if (token.empty()) fail(what, "empty value in the list", text);
    const auto v = axis_value_of(token);
    if (!v) fail(what, "'" + token + "' is neither a finite number nor a plain word", text);
    for (const AxisValue& seen : values)
      if (seen.text == v->text) fail(what, "duplicate value " + v->text, text);
    values.push_back(*v);
  }
  if (values.size() > kMaxAxisValues) fail(what, "too many values", text);
  return values;
}

Sweep parse_sweep_flag(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail("--sweep", "expected KEY=VALUES", text);
  Sweep s;
  s.key = text.substr(0, eq);
  if (!is_dotted_key(s.key)) fail("--sweep", "KEY must be a dotted scenario key (lidar.range_max)", text);
  s.label = s.key;
  s.values = parse_axis_values(text.substr(eq + 1), "--sweep " + s.key);
  s.from_flag = true;
  return s;
}

void apply_sweep_flags(ExperimentSpec& spec, const std::optional<std::string>& speeds,
                       const std::vector<std::string>& sweeps) {
  std::vector<std::string> replaced;  // keys whose values a flag set
  if (speeds) {
    Sweep* target = nullptr;
    for (Sweep& s : spec.sweeps)
      if (s.label == "speed") target = &s;
    if (!target && spec.sweeps.size() == 1) target = &spec.sweeps.front();
    if (!target)
      fail("--speeds",
           "experiment '" + spec.name + "' (" + spec.scenario_file.string() + ") has " +
               (spec.sweeps.empty() ? "no sweep" : "no axis labelled 'speed'"),
           *speeds);
    target->values.clear();
    for (const double v : parse_value_list(*speeds, "--speeds")) target->values.emplace_back(v);
    replaced.push_back(target->key);
  }
  std::vector<Sweep> added;
  for (const std::string& text : sweeps) {
    Sweep s = parse_sweep_flag(text);
    const bool again = std::find(replaced.begin(), replaced.end(), s.key) != replaced.end() ||
                       std::any_of(added.begin(), added.end(), [&](const Sweep& a) { return a.key == s.key; });
    if (again) fail("--sweep", "duplicate axis '" + s.key + "' (given twice, or also by --speeds)", text);
    const auto block = std::find_if(spec.sweeps.begin(), spec.sweeps.end(), [&](const Sweep& b) { return b.key == s.key; });
    if (block != spec.sweeps.end()) {
      block->values = s.values;
      replaced.push_back(s.key);
      continue;
    }
    if (std::any_of(spec.sweeps.begin(), spec.sweeps.end(), [&](const Sweep& b) { return b.label == s.label; }))
      fail("--sweep", "an axis of the experiment block is already labelled '" + s.label + "'", text);
    added.push_back(std::move(s));
  }
  std::sort(added.begin(), added.end(), [](const Sweep& a, const Sweep& b) { return a.key < b.key; });
  for (Sweep& s : added) spec.sweeps.push_back(std::move(s));
  for (const std::string& o : spec.overrides) {
    const std::string key = o.substr(0, o.find('='));
    for (const Sweep& s : spec.sweeps)
      if (s.key == key) fail("--set", "'" + key + "' is also swept (the sweep's value would replace it)", o);
  }
  if (condition_count(spec) > kMaxConditions)
    fail("--sweep", "the grid has more than " + std::to_string(kMaxConditions) + " conditions", spec.name);
}

std::size_t condition_count(const ExperimentSpec& spec) {
  std::size_t n = 1;
  for (const Sweep& s : spec.sweeps) n = std::min(n * s.values.size(), kMaxConditions + 1);
  return n;
}

std::string condition_label(const std::vector<AxisSetting>& axes) {
  std::string label;
  for (const AxisSetting& a : axes) label += (label.empty() ? "" : ",") + a.label + "=" + a.value.text;
  return label;
}

std::vector<Condition> conditions_of(const ExperimentSpec& spec) {
  const std::size_t n = condition_count(spec);
  if (n > kMaxConditions)
    fail("experiment.sweep", "the grid has more than " + std::to_string(kMaxConditions) + " conditions", spec.name);
  std::vector<Condition> out;
  for (std::size_t i = 0; i < n; ++i) {
    Condition c{static_cast<int>(i), "", std::nullopt, {}, spec.overrides};
    std::size_t rest = i;
    c.axes.resize(spec.sweeps.size());
    for (std::size_t a = spec.sweeps.size(); a-- > 0;) {  // last axis fastest
      const Sweep& s = spec.sweeps[a];
      c.axes[a] = AxisSetting{s.label, s.values[rest % s.values.size()]};
      rest /= s.values.size();
    }
    for (std::size_t a = 0; a < spec.sweeps.size(); ++a)
      c.overrides.push_back(spec.sweeps[a].key + "=" + c.axes[a].value.text);
    c.label = condition_label(c.axes);
    if (spec.sweeps.size() == 1) c.value = c.axes.front().value.number;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<AxisSetting> parse_condition_label(const std::string& label) {
  std::vector<AxisSetting> axes;
  if (label.empty()) return axes;
  for (const std::string& piece : split(label, ',')) {
    const auto eq = piece.find('=');
    const auto value = eq == std::string::npos ? std::nullopt : axis_value_of(piece.substr(eq + 1));
    if (eq == 0 || !value)
      throw InputError(describe_input_error("", 0, "condition", "expected LABEL=VALUE,... ", label));
    axes.push_back(AxisSetting{piece.substr(0, eq), *value});
  }
  return axes;
}

}  // namespace sidestep::bench
