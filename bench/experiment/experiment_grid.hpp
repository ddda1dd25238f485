#pragma once
/// Sweeps and grids: the axes of an experiment (the block's `sweep:`, then `--speeds` and
/// `--sweep KEY=VALUES`) and their cartesian product, the conditions. A condition's label
/// names every axis value in the spec's axis order, "speed=0.8,lidar.range_max=3"; with one
/// axis it is today's "speed=0.4" (the label is an input of derive_trial_seed).
#include <optional>
#include <string>
#include <vector>

#include "bench/experiment/experiment_spec.hpp"

namespace sidestep::bench {

/// A grid larger than this many conditions is refused.
inline constexpr std::size_t kMaxConditions = 10000;

/// VALUES of an axis: "0,0.2" or "on,off" (each a finite number or a plain word
/// [A-Za-z][A-Za-z0-9_-]*), or "A:B:STEP" (numbers A + i * STEP, B inclusive within 1e-9).
/// Throws InputError naming `what` and the text (empty list, empty item, bad range, duplicate).
std::vector<AxisValue> parse_axis_values(const std::string& text, const std::string& what);

/// One item of a value list (or a YAML list's scalar): a finite number or a plain word;
/// nullopt otherwise.
std::optional<AxisValue> axis_value_of(const std::string& token);

/// `--sweep KEY=VALUES`: the axis KEY (its label is KEY). Throws InputError naming --sweep.
Sweep parse_sweep_flag(const std::string& text);

/// Applies the flags to the block's axes: `speeds` replaces the values of the axis labelled
/// "speed" (or of the only axis); each --sweep replaces the values of the block axis with
/// its key, or adds an axis after the block's, the added ones sorted by key (so flag order
/// changes no label and no seed). Throws InputError for a duplicate axis, a --speeds without
/// an axis, or a --set of a swept key.
void apply_sweep_flags(ExperimentSpec& spec, const std::optional<std::string>& speeds,
                       const std::vector<std::string>& sweeps);

/// The conditions, first axis outermost (row-major). Throws InputError past kMaxConditions.
std::vector<Condition> conditions_of(const ExperimentSpec& spec);

/// The product of the axes' sizes (1 without a sweep).
std::size_t condition_count(const ExperimentSpec& spec);

/// "speed=0.8,lidar.range_max=3" back to its settings (records keep only the label's text
/// as the identity; this is its one reader). "" gives none. Throws InputError on bad text.
std::vector<AxisSetting> parse_condition_label(const std::string& label);

/// "speed=0.8,lidar.range_max=3" from settings; the one writer of labels.
std::string condition_label(const std::vector<AxisSetting>& axes);

}  // namespace sidestep::bench
