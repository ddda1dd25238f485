#pragma once
/// What one experiment runs: the scenario file, the methods, the trials per condition, the
/// condition sweep (a --set key and its values) and the paper's figure to print beside ours.
/// Parsed from the `experiment:` block at the end of a scenario YAML, then narrowed by the
/// CLI (--trials, --speeds, --methods, --seed).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace sidestep::bench {

/// One swept scenario key: each value is applied as `--set key=value` to the scenario.
struct Sweep {
  std::string key;             ///< dotted --set key, e.g. "agents.0.speed"
  std::string label = "value"; ///< record/column name of the value, e.g. "speed"
  std::string unit;            ///< e.g. "m/s"; display only
  std::vector<double> values;  ///< in sweep order; each a condition
  int line = 0;                ///< 1-based line of `sweep.key` in the file (0: not from a file)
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
  std::optional<Sweep> sweep;          ///< none: one condition, label ""
  std::uint64_t seed = 1;              ///< base seed of derive_trial_seed
  PaperFigure paper;
  std::vector<std::string> overrides;  ///< extra --set KEY=VALUE applied to every condition
  /// Every parameter in effect per method and condition (bench/experiment_parameters.hpp);
  /// filled when experiment.json is first written, kept through merges. Null: not recorded.
  nlohmann::ordered_json parameters;
};

/// One swept point. Without a sweep there is exactly one, with an empty label.
struct Condition {
  int index = 0;
  std::string label;                   ///< "speed=0.4" (seed input and record key)
  std::optional<double> value;         ///< 0.4
  std::vector<std::string> overrides;  ///< spec.overrides + "agents.0.speed=0.4"
};

/// Parses the `experiment:` mapping (may be null: all defaults). Throws InputError naming
/// file, key, line and value for unknown keys, wrong types, out-of-range values or a
/// method not in `known_methods` (an empty list skips that check).
ExperimentSpec parse_experiment_block(const YAML::Node& block, const std::filesystem::path& file,
                                      const std::vector<std::string>& known_methods);

/// The conditions of a spec in sweep order.
std::vector<Condition> conditions_of(const ExperimentSpec& spec);

/// Shortest decimal text of a sweep value, rounded to 1e-9 ("0.4", not "0.40000000000000002").
std::string format_condition_value(double value);

/// "0.4,0.6,1" or "A:B:STEP" (inclusive of B within 1e-9). Throws InputError naming `what`.
std::vector<double> parse_value_list(const std::string& text, const std::string& what);

/// "proposed,baseline": non-empty, no duplicates, each in `known`. Throws InputError.
std::vector<std::string> parse_method_list(const std::string& text, const std::string& what,
                                           const std::vector<std::string>& known);

}  // namespace sidestep::bench
