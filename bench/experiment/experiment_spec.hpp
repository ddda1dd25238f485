#pragma once
/// What one experiment runs: the scenario file, the methods, the trials per condition, the
/// sweep axes (--set keys and their values; several form a grid) and the paper's figure to
/// print beside ours. Parsed from the `experiment:` block at the end of a scenario YAML, then
/// narrowed by the CLI (--trials, --speeds, --sweep, --methods, --seed).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace sidestep::bench {

/// One value of a sweep axis: a finite number or a plain word ("on", "social_force").
struct AxisValue {
  std::string text;              ///< as applied by --set: format_condition_value of a number, or the word
  std::optional<double> number;  ///< set for a number
  AxisValue() = default;
  AxisValue(double v);  // implicit on purpose: a numeric axis reads {0.4, 0.8}
  static AxisValue word(const std::string& w);
  bool operator==(const AxisValue&) const = default;
};

/// One swept scenario key (an axis): each value is applied as `--set key=value` to the scenario.
struct Sweep {
  std::string key;             ///< dotted --set key, e.g. "obstacles.0.speed"
  std::string label = "value"; ///< record/column name of the value, e.g. "speed"
  std::string unit;            ///< e.g. "m/s"; display only
  std::vector<AxisValue> values;  ///< in sweep order
  int line = 0;                ///< 1-based line of the axis' `key` in the file (0: not from a file)
  bool from_flag = false;      ///< given by --sweep (error messages name the flag)
};

/// The paper's reported result for this study (the anchors of `reproduce`).
struct PaperFigure {
  std::string text;                    ///< verbatim claim shown in summary.md ("" if none)
  std::string method = "proposed";     ///< our method the claim is about
  std::optional<double> success_rate;  ///< [0..1] overall rate the paper reports, if any
  std::optional<double> margin;        ///< [0..1] "outperforms <margin_over> by", if any
  std::string margin_over = "baseline";  ///< the method the margin is over
};

struct ExperimentSpec {
  std::string name;                    ///< record key; defaults to the file's stem
  std::filesystem::path scenario_file; ///< the YAML it came from
  long trials = 50;                    ///< per method per condition
  std::vector<std::string> methods{"proposed"};
  std::vector<Sweep> sweeps;           ///< grid axes in canonical order; none: one condition, label ""
  std::uint64_t seed = 1;              ///< base seed of derive_trial_seed
  PaperFigure paper;
  std::vector<std::string> overrides;  ///< extra --set KEY=VALUE applied to every condition
  std::filesystem::path scene_file;    ///< `experiment.scenario`: the scene the conditions load ("": scenario_file)
  /// Every parameter in effect per method and condition (bench/experiment/experiment_parameters.hpp);
  /// filled when experiment.json is first written, kept through merges. Null: not recorded.
  nlohmann::ordered_json parameters;
};

/// One axis' value in one condition.
struct AxisSetting {
  std::string label;  ///< Sweep::label
  AxisValue value;
  bool operator==(const AxisSetting&) const = default;
};

/// One point of the grid. Without a sweep there is exactly one, with an empty label.
struct Condition {
  int index = 0;
  std::string label;                   ///< "speed=0.4", "speed=0.8,lidar.range_max=3" (seed input, record key)
  std::optional<double> value;         ///< a single numeric axis' value (0.4); none for grids
  std::vector<AxisSetting> axes;       ///< every axis' value, in the spec's axis order
  std::vector<std::string> overrides;  ///< spec.overrides + "obstacles.0.speed=0.4" + ...
};

/// Parses the `experiment:` mapping (may be null: all defaults). Throws InputError naming
/// file, key, line and value for unknown keys, wrong types, out-of-range values or a
/// method not in `known_methods` (an empty list skips that check).
ExperimentSpec parse_experiment_block(const YAML::Node& block, const std::filesystem::path& file,
                                      const std::vector<std::string>& known_methods);

/// Shortest decimal text of a sweep value, rounded to 1e-9 ("0.4", not "0.40000000000000002").
std::string format_condition_value(double value);

/// `token` as a number when all of it is one (std::stod: may be inf or nan), else nullopt.
std::optional<double> number_of(const std::string& token);

/// "0.4,0.6,1" or "A:B:STEP" (inclusive of B within 1e-9). Throws InputError naming `what`.
std::vector<double> parse_value_list(const std::string& text, const std::string& what);

/// "proposed,baseline": non-empty, no duplicates, each in `known`. Throws InputError.
std::vector<std::string> parse_method_list(const std::string& text, const std::string& what,
                                           const std::vector<std::string>& known);

}  // namespace sidestep::bench
