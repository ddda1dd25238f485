#pragma once
/// The paper's Fig. 7 (footprints every 0.2 s) and Fig. 8 (v, omega, heading over time) for
/// `reproduce`: head-on trial 0 at 0.4, 0.8 and 1.2 m/s for each method, re-run with the
/// very seed its trials.jsonl record carries (derive_trial_seed), so the figure shows a
/// trial that is counted in the table.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/experiment/experiment_command.hpp"

namespace sidestep::bench {

/// Speeds [m/s] the paper's Figs. 7-8 show.
inline const std::vector<double> kPaperFigureSpeeds{0.4, 0.8, 1.2};

/// Writes DIR/fig7_headon_trajectories.svg and DIR/fig8_headon_motion.svg from the head-on
/// experiment as prepared for the run (its spec gives seed, name, conditions, methods).
/// Speeds the spec does not sweep are skipped. Returns the files written.
std::vector<std::filesystem::path> write_paper_trial_figures(const std::filesystem::path& out_dir,
                                                             const PreparedExperiment& headon);

}  // namespace sidestep::bench
