#pragma once
/// One line of trials.jsonl: which trial it was (experiment, method, condition, trial, seed)
/// and everything TrialResult measured. Also the experiment.json that describes the specs
/// an output directory was written from (so `merge` needs no scenario files).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/experiment/experiment_spec.hpp"
#include "bench/trial/trial.hpp"

namespace sidestep::bench {

/// The identity of a trial; unique within an output directory.
struct TrialKey {
  std::string experiment;
  std::string method;
  std::string condition;  ///< Condition::label, "" without a sweep
  long trial = 0;
  auto operator<=>(const TrialKey&) const = default;
};

struct TrialRecord {
  TrialKey key;
  int condition_index = 0;             ///< position in the grid (ordering only)
  std::optional<double> condition_value;  ///< a single numeric axis' value; none for grids
  std::vector<AxisSetting> axes;       ///< every axis' value (read back from the label)
  std::uint64_t seed = 0;
  TrialResult result;
};

/// Orders by experiment, method, condition index, trial: the order of summaries and merges.
bool record_order(const TrialRecord& a, const TrialRecord& b);

/// A TrialResult's fields, the one shape `run` prints and trials.jsonl holds (after the key
/// fields). The wall-clock fields (perception/planning_us_median, wall_time_s) only when
/// `with_timing`, so `run`'s default line is bit-stable.
nlohmann::ordered_json trial_result_json(const TrialResult& t, bool with_timing);
/// Fields in the documented order (bench/SHARDING.md lists them): the key, the seed, then
/// trial_result_json with timing.
nlohmann::ordered_json record_to_json(const TrialRecord& r);
/// Throws InputError naming file, line and the missing/bad field.
TrialRecord record_from_json(const nlohmann::json& j, const std::string& file, long line);
/// One JSON object on one line, newline included.
std::string record_line(const TrialRecord& r);

/// True when both records hold the same bits in every field that the seed determines, i.e.
/// all but wall_time_s, perception_us_median and planning_us_median (wall-clock figures).
bool same_deterministic_fields(const TrialRecord& a, const TrialRecord& b);

/// How much of a trials file is whole lines.
struct TrialsFileExtent {
  std::uintmax_t complete_bytes = 0; ///< bytes up to and including the last '\n'
  bool partial_tail = false;         ///< bytes after the last '\n' (a killed write) were dropped
};

struct TrialsFile : TrialsFileExtent {
  std::vector<TrialRecord> records;  ///< in file order
};

/// Calls visit(record, line) for each record of DIR/trials.jsonl in file order, holding one
/// line in memory at a time (absent file: no call). A partial last line is dropped and
/// flagged; a malformed complete line throws InputError naming file and line.
TrialsFileExtent for_each_record(const std::filesystem::path& path,
                                 const std::function<void(const TrialRecord&, long line)>& visit);
/// for_each_record collected into a vector.
TrialsFile read_trials_file(const std::filesystem::path& path);

/// experiment.json: {"experiments": [spec, ...]}. Sweep values, trials, methods, seed, paper.
nlohmann::json spec_to_json(const ExperimentSpec& spec);
ExperimentSpec spec_from_json(const nlohmann::json& j, const std::string& file);
void write_specs_file(const std::filesystem::path& path, const std::vector<ExperimentSpec>& specs);
/// Absent file: empty list. Malformed: InputError.
std::vector<ExperimentSpec> read_specs_file(const std::filesystem::path& path);

}  // namespace sidestep::bench
