#pragma once
/// `sidestep reproduce [--quick] [--jobs N] [--out DIR] [--resume]`: the paper's four
/// simulation studies (Section IV-A) at its sizes, then one summary.md with the paper beside
/// ours, the command, the git revision, the wall time and the machine.
///
/// Full:   zshape3 50 + zshape6 50 + forest 50 + person 50 + headon 9 x 200 x 2 = 3,800 trials.
/// --quick: every study at round(trials / 10) (at least 1) trials per method per condition:
///          5 + 5 + 5 + 5 + 9 x 20 x 2 = 380 trials, exactly 10 %.
/// --extended: the paper's studies with the baseline beside proposed in each (+200 trials), then
///             extended_studies() at their blocks' sizes.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/experiment/experiment_command.hpp"

namespace sidestep::bench {

/// The studies in the order reproduce runs them (scenario names under scenarios/).
std::vector<std::string> reproduce_studies();

/// A study beyond the paper's that `reproduce --extended` runs (scenarios/<scenario>.yaml,
/// at its experiment block's trials per cell).
struct ExtendedStudy {
  std::string scenario;
  std::string about;  ///< one line: what it sweeps and which issue added it
};

/// The --extended table, in the order it runs; grows with later studies.
std::vector<ExtendedStudy> extended_studies();

/// Trials per method per condition under --quick: max(1, round(full / 10)).
long quick_trials(long full_trials);

struct ReproduceArgs {
  bool quick = false;
  bool extended = false;          ///< also run extended_studies()
  int jobs = 0;                   ///< 0 = all cores
  std::filesystem::path out;      ///< empty: results/ (full) or out/quick (--quick)
  bool resume = false;            ///< continue each study's trials.jsonl
};

/// "model name" of /proc/cpuinfo ("unknown" if absent) and the core count.
std::string machine_description();
/// `git rev-parse --short HEAD` of the source tree (+ "-dirty"), or "unknown".
std::string git_revision();

/// Runs every study into OUT/<study>/, then OUT/summary.md and OUT/summary.csv.
/// Returns the combined summary rows. `trial` empty = run_trial.
std::vector<SummaryRow> run_reproduce(const ReproduceArgs& args, const std::string& command_line,
                                      const std::vector<std::string>& known_methods,
                                      const TrialFunction& trial = {});

/// The plots of the rendering issue: OUT/<experiment>_success_rate.svg for each swept
/// experiment (success rate against the swept speed per method, 95 % Wilson intervals),
/// drawn by render::success_rate_svg from the summary rows.
void write_reproduce_plots(const std::filesystem::path& out_dir, const std::vector<SummaryRow>& rows);

}  // namespace sidestep::bench
