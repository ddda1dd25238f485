// Flattening a YAML block into leaves, and the strict reader's checks.
#include "sim/param_reader.hpp"

#include "core/limits.hpp"

#include <cmath>
#include <stdexcept>

namespace sidestep::sim {

namespace {

/// 1-based line; 0 for a value `--set` put in (parsed on its own, it sits at position 0,
/// where no value of a scenario file can: the file's first key is there).
int line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() || m.pos == 0 ? 0 : m.line + 1;
}

std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

void flatten_into(const YAML::Node& node, const std::string& key, std::vector<ParamValue>& out) {
  if (node.IsMap() && node.size() > 0) {
    for (const auto& kv : node) flatten_into(kv.second, key + "." + kv.first.Scalar(), out);
    return;
  }
  out.push_back({key, flow_text(node), node.IsScalar(), line_of(node)});
}

double parse_bound(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  const auto last = text.find_last_not_of(' ');
  if (first == std::string::npos) throw std::invalid_argument("empty interval bound");
  const std::string t = text.substr(first, last - first + 1);
  if (t == "inf") return HUGE_VAL;
  if (t == "-inf") return -HUGE_VAL;
  std::size_t used = 0;
  const double v = std::stod(t, &used);
  if (used != t.size()) throw std::invalid_argument("bad interval bound '" + t + "'");
  return v;
}

}  // namespace

std::vector<ParamValue> flatten_params(const YAML::Node& node, const std::string& prefix) {
  std::vector<ParamValue> out;
  if (node.IsMap()) {
    for (const auto& kv : node) flatten_into(kv.second, prefix + "." + kv.first.Scalar(), out);
  } else {
    flatten_into(node, prefix, out);
  }
  return out;
}

bool Interval::contains(double v) const {
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

Interval parse_interval(const std::string& text) {
  Interval r;
  if (text.empty()) return r;
  const auto comma = text.find(',');
  if (text.size() < 5 || comma == std::string::npos || (text.front() != '[' && text.front() != '(') ||
      (text.back() != ']' && text.back() != ')'))
    throw std::invalid_argument("malformed interval '" + text + "'");
  r.lo_open = text.front() == '(';
  r.hi_open = text.back() == ')';
  r.lo = parse_bound(text.substr(1, comma - 1));
  r.hi = parse_bound(text.substr(comma + 1, text.size() - comma - 2));
  if (!(r.lo <= r.hi)) throw std::invalid_argument("empty interval '" + text + "'");
  return r;
}

ParamReader::ParamReader(std::string file, const std::vector<ParamValue>& values, std::string prefix)
    : KeyedArchive(std::move(prefix)), file_(std::move(file)), values_(values) {}

const ParamValue* ParamReader::take(const std::string& key) {
  for (const ParamValue& v : values_) {
    if (v.key != key) continue;
    taken_.insert(key);
    return &v;
  }
  return nullptr;
}

void ParamReader::fail(const ParamValue& v, const std::string& message) const {
  throw InputError(describe_input_error(file_, v.line, v.key, v.line == 0 ? message + " (set on the command line)" : message,
                                        v.text));
}

void ParamReader::check_range(const ParamValue& v, double value, const char* range) const {
  if (!std::isfinite(value)) fail(v, "must be finite (NaN/inf given)");
  if (std::abs(value) > kMaxScenarioMagnitude)
    fail(v, "magnitude above the limit of " + shorten_for_message(std::to_string(static_cast<long>(kMaxScenarioMagnitude))));
  const Interval r = parse_interval(range);
  if (r.contains(value)) return;
  const std::string text = range;
  if (!std::isinf(r.hi)) fail(v, "out of range " + text);
  // Bounded below only: the scenario reader's words.
  const std::string lo = text.substr(1, text.find(',') - 1);
  if (r.lo == 0.0) fail(v, r.lo_open ? "must be positive" : "must not be negative");
  fail(v, std::string(r.lo_open ? "must be above " : "must be at least ").append(lo));
}

void ParamReader::finish() const {
  const std::string inside = prefix().empty() ? "" : prefix() + ".";
  for (const ParamValue& v : values_)
    if (taken_.count(v.key) == 0 && v.key.compare(0, inside.size(), inside) == 0) {
      ParamValue named = v;  // like the scenario reader, an unknown key's value is its name
      named.text = v.key.substr(v.key.rfind('.') + 1);
      fail(named, "unknown key");
    }
}

}  // namespace sidestep::sim
