#pragma once
/// `sidestep merge DIR... --out DIR`: the union of several output directories (shards of
/// one sweep, or different experiments). Records are deduplicated by TrialKey; two records
/// of one key that differ in a deterministic field are an error (they cannot both be right).
#include <filesystem>
#include <string>
#include <vector>

#include "bench/experiment/experiment_record.hpp"

namespace sidestep::bench {

struct MergeResult {
  std::vector<TrialRecord> records;   ///< record_order, unique keys
  std::vector<ExperimentSpec> specs;  ///< one per experiment name
  long duplicates = 0;                ///< identical duplicates dropped
  long partial_lines = 0;             ///< inputs whose partial last line was dropped
};

/// Reads DIR/trials.jsonl and DIR/experiment.json of every input. Throws InputError for a
/// missing trials.jsonl, conflicting duplicates, or specs of one name that disagree.
MergeResult merge_outputs(const std::vector<std::filesystem::path>& inputs);

/// Writes out/trials.jsonl (sorted), out/experiment.json, out/summary.csv, out/summary.md.
void write_merged(const MergeResult& merged, const std::filesystem::path& out_dir, const std::string& command);

}  // namespace sidestep::bench
