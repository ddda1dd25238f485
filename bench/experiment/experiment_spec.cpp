#include "bench/experiment/experiment_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "bench/experiment/experiment_grid.hpp"
#include "core/input_error.hpp"

namespace sidestep::bench {
namespace {

constexpr long kMaxTrials = 1000000;
constexpr std::size_t kMaxSweepValues = 10000;

struct BlockReader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message,
                         const std::string& value = {}) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw InputError(describe_input_error(file, line, key, message, value));
  }

  static std::string text_of(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    std::ostringstream os;
    os << node;
    return os.str();
  }

  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a scalar", text_of(node));
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    const std::string s = scalar(node, key);
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected a number", s);
    }
    if (!std::isfinite(v)) fail(node, key, "expected a finite number", s);
    return v;
  }

  long integer(const YAML::Node& node, const std::string& key, long lo, long hi) const {
    const std::string s = scalar(node, key);
    long v = 0;
    try {
      v = node.as<long>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected an integer", s);
    }
    if (v < lo || v > hi)
      fail(node, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", s);
    return v;
  }

  double rate(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (v < 0.0 || v > 1.0) fail(node, key, "must be a fraction in [0, 1]", scalar(node, key));
    return v;
  }

  void only_keys(const YAML::Node& map, const std::string& where,
                 const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, where, "expected a mapping", text_of(map));
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, where.empty() ? k : where + "." + k, "unknown key (allowed: " + list + ")", k);
      }
    }
  }
};

/// One axis at `where` ("experiment.sweep" or "experiment.sweep.N"); `label` is its default.
Sweep parse_axis(const BlockReader& r, const YAML::Node& node, const std::string& where, const std::string& label) {
  r.only_keys(node, where, {"key", "label", "unit", "values"});
  Sweep sweep;
  sweep.label = label;
  if (!node["key"]) r.fail(node, where + ".key", "missing (the --set key to sweep)");
  sweep.key = r.scalar(node["key"], where + ".key");
  sweep.line = node["key"].Mark().line + 1;
  if (sweep.key.empty() || sweep.key.find_first_of("=,\" ") != std::string::npos)
    r.fail(node["key"], where + ".key", "must be a dotted key without '=', ',', '\"' or space", sweep.key);
  if (node["label"]) sweep.label = r.scalar(node["label"], where + ".label");
  else if (label.empty()) sweep.label = sweep.key;
  if (sweep.label.empty() || sweep.label.find_first_of("=,\" ") != std::string::npos)
    r.fail(node["label"], where + ".label", "must be a plain word", sweep.label);
  if (node["unit"]) sweep.unit = r.scalar(node["unit"], where + ".unit");
  const YAML::Node values = node["values"];
  if (!values) r.fail(node, where + ".values", "missing (a list or \"A:B:STEP\")");
  if (values.IsSequence()) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string key = where + ".values." + std::to_string(i);
      const std::string text = r.scalar(values[i], key);
      const auto v = axis_value_of(text);
      if (!v) r.fail(values[i], key, "expected a finite number or a plain word", text);
      for (const AxisValue& seen : sweep.values)
        if (seen.text == v->text) r.fail(values[i], key, "duplicate value", text);
      sweep.values.push_back(*v);
    }
    if (sweep.values.empty()) r.fail(values, where + ".values", "must not be empty");
  } else {
    const std::string text = r.scalar(values, where + ".values");
    try {
      sweep.values = parse_axis_values(text, where + ".values");
    } catch (const InputError& e) {
      r.fail(values, where + ".values", e.what(), text);
    }
  }
  return sweep;
}

/// `sweep:` is one axis (a mapping; label defaults to "value") or a list of axes (each
/// label defaults to its key). Keys and labels must be unique.
std::vector<Sweep> parse_sweeps(const BlockReader& r, const YAML::Node& node) {
  std::vector<Sweep> axes;
  if (!node.IsSequence()) {
    axes.push_back(parse_axis(r, node, "experiment.sweep", "value"));
    return axes;
  }
  if (node.size() == 0) r.fail(node, "experiment.sweep", "expected at least one axis");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string where = "experiment.sweep." + std::to_string(i);
    Sweep axis = parse_axis(r, node[i], where, "");
    for (const Sweep& seen : axes) {
      if (seen.key == axis.key) r.fail(node[i]["key"], where + ".key", "duplicate axis", axis.key);
      if (seen.label == axis.label) r.fail(node[i], where + ".label", "duplicate axis label", axis.label);
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

PaperFigure parse_paper(const BlockReader& r, const YAML::Node& node) {
  r.only_keys(node, "experiment.paper", {"text", "method", "success_rate", "margin", "margin_over"});
  PaperFigure p;
  if (node["text"]) p.text = r.scalar(node["text"], "experiment.paper.text");
  if (node["method"]) p.method = r.scalar(node["method"], "experiment.paper.method");
  if (node["success_rate"]) p.success_rate = r.rate(node["success_rate"], "experiment.paper.success_rate");
  if (node["margin"]) p.margin = r.rate(node["margin"], "experiment.paper.margin");
  if (node["margin_over"]) p.margin_over = r.scalar(node["margin_over"], "experiment.paper.margin_over");
  return p;
}

}  // namespace

ExperimentSpec parse_experiment_block(const YAML::Node& block, const std::filesystem::path& file,
                                      const std::vector<std::string>& known_methods) {
  const BlockReader r{file.string()};
  ExperimentSpec spec;
  spec.scenario_file = file;
  spec.name = file.stem().string();
  if (!block || block.IsNull()) return spec;
  r.only_keys(block, "experiment", {"name", "scenario", "trials", "methods", "seed", "sweep", "paper"});
  if (block["name"]) {
    spec.name = r.scalar(block["name"], "experiment.name");
    if (spec.name.empty() || spec.name.find_first_of("/\\\" ") != std::string::npos)
      r.fail(block["name"], "experiment.name", "must be a non-empty word without / \\ \" or space",
             spec.name);
  }
  if (block["scenario"]) {
    const std::string scene = r.scalar(block["scenario"], "experiment.scenario");
    spec.scene_file = file.parent_path() / scene;
    if (scene.empty() || !std::filesystem::is_regular_file(spec.scene_file))
      r.fail(block["scenario"], "experiment.scenario", "no such scenario file beside this one", scene);
  }
  if (block["trials"]) spec.trials = r.integer(block["trials"], "experiment.trials", 1, kMaxTrials);
  if (block["seed"]) {
    const std::string s = r.scalar(block["seed"], "experiment.seed");
    try {
      spec.seed = block["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      r.fail(block["seed"], "experiment.seed", "expected an unsigned 64-bit integer", s);
    }
  }
  if (const YAML::Node m = block["methods"]) {
    if (!m.IsSequence() || m.size() == 0)
      r.fail(m, "experiment.methods", "expected a non-empty list of method names", BlockReader::text_of(m));
    spec.methods.clear();
    for (std::size_t i = 0; i < m.size(); ++i) {
      const std::string key = "experiment.methods." + std::to_string(i);
      const std::string name = r.scalar(m[i], key);
      if (!known_methods.empty() &&
          std::find(known_methods.begin(), known_methods.end(), name) == known_methods.end())
        r.fail(m[i], key, "unknown method", name);
      if (std::find(spec.methods.begin(), spec.methods.end(), name) != spec.methods.end())
        r.fail(m[i], key, "duplicate method", name);
      spec.methods.push_back(name);
    }
  }
  if (block["sweep"]) spec.sweeps = parse_sweeps(r, block["sweep"]);
  if (block["paper"]) spec.paper = parse_paper(r, block["paper"]);
  return spec;
}

std::string format_condition_value(double value) {
  const double rounded = std::round(value * 1e9) / 1e9;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", rounded == 0.0 ? 0.0 : rounded);
  return buf;
}

std::optional<double> number_of(const std::string& token) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (token.empty() || used != token.size()) return std::nullopt;
  return v;
}

namespace {

double parse_finite(const std::string& token, const std::string& what, const std::string& whole) {
  const std::optional<double> v = number_of(token);
  if (!v || !std::isfinite(*v))
    throw InputError(describe_input_error("<command line>", 0, what, "'" + token + "' is not a finite number", whole));
  return *v;
}

}  // namespace

std::vector<double> parse_value_list(const std::string& text, const std::string& what) {
  auto fail = [&](const std::string& msg) {
    throw InputError(describe_input_error("<command line>", 0, what, msg, text));
  };
  std::vector<std::string> parts;
  const bool range = text.find(':') != std::string::npos;
  const char sep = range ? ':' : ',';
  std::string cur;
  for (const char c : text) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  parts.push_back(cur);
  std::vector<double> values;
  if (range) {
    if (parts.size() != 3) fail("a range is A:B:STEP");
    const double a = parse_finite(parts[0], what, text), b = parse_finite(parts[1], what, text),
                 step = parse_finite(parts[2], what, text);
    if (!(step > 0.0)) fail("STEP must be > 0");
    if (b < a) fail("B must be >= A");
    const double span = (b - a) / step;
    if (span + 1.0 > static_cast<double>(kMaxSweepValues)) fail("too many values");
    const auto n = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
    for (std::size_t i = 0; i < n; ++i)
      values.push_back(std::round((a + static_cast<double>(i) * step) * 1e9) / 1e9);
  } else {
    for (const auto& p : parts) values.push_back(parse_finite(p, what, text));
    if (values.size() > kMaxSweepValues) fail("too many values");
  }
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (format_condition_value(values[i]) == format_condition_value(values[j]))
        fail("duplicate value " + format_condition_value(values[i]));
  return values;
}

std::vector<std::string> parse_method_list(const std::string& text, const std::string& what,
                                           const std::vector<std::string>& known) {
  std::vector<std::string> out;
  std::string cur;
  auto push = [&] {
    std::string known_list;
    for (const auto& k : known) known_list += (known_list.empty() ? "" : ", ") + k;
    if (cur.empty()) throw InputError(describe_input_error("<command line>", 0, what, "empty method name", text));
    if (!known.empty() && std::find(known.begin(), known.end(), cur) == known.end())
      throw InputError(describe_input_error("<command line>", 0, what,
                                            "unknown method '" + cur + "' (known: " + known_list + ")", text));
    if (std::find(out.begin(), out.end(), cur) != out.end())
      throw InputError(describe_input_error("<command line>", 0, what, "duplicate method '" + cur + "'", text));
    out.push_back(cur);
    cur.clear();
  };
  for (const char c : text) {
    if (c == ',') push();
    else if (c != ' ') cur += c;
  }
  push();
  return out;
}

}  // namespace sidestep::bench
