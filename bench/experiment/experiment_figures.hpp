#pragma once
/// The figures of a grid (an experiment with two or more sweep axes), from its summary rows:
/// DIR/<experiment>_success_by_<axis>.svg, the success rate per method against each axis
/// pooled over the other axes (95 % Wilson intervals of the pooled counts), and
/// DIR/<experiment>_heatmap_<axis>_<axis>.svg, for each pair of axes a heat map per method
/// (cells pooled over the remaining axes). One-axis experiments get none here (`reproduce`
/// draws the head-on speed sweep).
#include <filesystem>
#include <vector>

#include "bench/experiment/experiment_spec.hpp"
#include "bench/experiment/summary_stats.hpp"

namespace sidestep::bench {

/// Writes the figures of every grid spec; returns the files written, in order.
std::vector<std::filesystem::path> write_grid_figures(const std::filesystem::path& dir,
                                                      const std::vector<ExperimentSpec>& specs,
                                                      const std::vector<SummaryRow>& rows);

}  // namespace sidestep::bench
