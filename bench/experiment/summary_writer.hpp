#pragma once
/// summary.csv (one typed row per experiment x method x condition, overall rows included)
/// and summary.md (the same with the paper's figure beside ours and, where the paper gives
/// a margin over the baseline, both readings of it: percentage points and relative).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/experiment/experiment_spec.hpp"
#include "bench/experiment/summary_stats.hpp"

namespace sidestep::bench {

/// Lines printed at the top of summary.md ("command", "git revision", "wall time", ...).
using SummaryHeader = std::vector<std::pair<std::string, std::string>>;

/// "91.1 %" (one decimal); "n/a" for NaN.
std::string format_percent(double fraction);

/// The two readings of "proposed outperforms baseline by m" for a proposed rate p:
/// percentage points (baseline = p - m) and relative (baseline = p / (1 + m)).
struct MarginReadings {
  double baseline_if_points = 0.0;
  double baseline_if_relative = 0.0;
};
MarginReadings paper_margin_readings(double proposed_rate, double margin);

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows,
                       const std::vector<ExperimentSpec>& specs);

void write_summary_md(const std::filesystem::path& path, const std::string& title,
                      const SummaryHeader& header, const std::vector<ExperimentSpec>& specs,
                      const std::vector<SummaryRow>& rows);

/// summarize(trials), then DIR/summary.csv and DIR/summary.md; returns the rows.
std::vector<SummaryRow> write_summaries(const std::filesystem::path& dir, const std::string& title,
                                        const SummaryHeader& header, const std::vector<ExperimentSpec>& specs,
                                        const std::vector<TrialRow>& trials);

}  // namespace sidestep::bench
