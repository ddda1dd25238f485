#include "bench/experiment/experiment_merge.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "bench/experiment/experiment_figures.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"

namespace sidestep::bench {
namespace fs = std::filesystem;

namespace {

/// Specs agree when everything but the scenario file's path (machines differ) is equal.
bool same_spec(const ExperimentSpec& a, const ExperimentSpec& b) {
  nlohmann::json ja = spec_to_json(a), jb = spec_to_json(b);
  ja.erase("scenario_file");
  jb.erase("scenario_file");
  return ja == jb;
}

std::string describe_key(const TrialKey& k) {
  return k.experiment + "/" + k.method + "/" + (k.condition.empty() ? "-" : k.condition) + "/trial " +
         std::to_string(k.trial);
}

}  // namespace

MergeResult merge_outputs(const std::vector<fs::path>& inputs) {
  if (inputs.empty())
    throw InputError(describe_input_error("<command line>", 0, "DIR", "merge needs at least one directory"));
  MergeResult out;
  std::map<TrialKey, std::pair<TrialRecord, fs::path>> by_key;
  for (const fs::path& dir : inputs) {
    const fs::path file = dir / "trials.jsonl";
    if (!fs::is_regular_file(file))
      throw InputError(describe_input_error(file.string(), 0, "DIR", "no trials.jsonl in this directory",
                                            dir.string()));
    const TrialsFile trials = read_trials_file(file);
    out.partial_lines += trials.partial_tail ? 1 : 0;
    for (const TrialRecord& r : trials.records) {
      const auto [it, inserted] = by_key.emplace(r.key, std::make_pair(r, file));
      if (inserted) continue;
      if (!same_deterministic_fields(it->second.first, r))
        throw InputError(describe_input_error(file.string(), 0, "trial",
                                              "conflicts with the record of the same trial in " +
                                                  it->second.second.string(),
                                              describe_key(r.key)));
      ++out.duplicates;
    }
    for (const ExperimentSpec& s : read_specs_file(dir / "experiment.json")) {
      const auto same_name = std::find_if(out.specs.begin(), out.specs.end(),
                                          [&](const ExperimentSpec& o) { return o.name == s.name; });
      if (same_name == out.specs.end()) out.specs.push_back(s);
      else if (!same_spec(*same_name, s))
        throw InputError(describe_input_error((dir / "experiment.json").string(), 0, "experiments",
                                              "disagrees with an earlier directory's spec of this experiment "
                                              "(trials, methods, sweep or seed)",
                                              s.name));
    }
  }
  for (auto& [k, v] : by_key) out.records.push_back(std::move(v.first));
  std::sort(out.records.begin(), out.records.end(), record_order);
  return out;
}

void write_merged(const MergeResult& merged, const fs::path& out_dir, const std::string& command) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    throw_output_error(out_dir, "--out", "cannot create directory");
  const fs::path tmp = out_dir / "trials.jsonl.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const TrialRecord& r : merged.records) out << record_line(r);
    if (!out) throw_output_error(tmp, "--out", "cannot write");
  }
  fs::rename(tmp, out_dir / "trials.jsonl");
  write_specs_file(out_dir / "experiment.json", merged.specs);
  const SummaryHeader header{{"command", "`" + command + "`"},
                             {"records", std::to_string(merged.records.size()) + " (" +
                                             std::to_string(merged.duplicates) + " identical duplicates dropped)"}};
  const auto rows = write_summaries(out_dir, "sidestep merged results", header, merged.specs,
                                    rows_of(merged.records));
  write_grid_figures(out_dir, merged.specs, rows);
}

}  // namespace sidestep::bench
