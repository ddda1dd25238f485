#pragma once
/// summary.md's check of issue 12's goals: for every study and condition run by both the
/// candidate and the reference method, whether the candidate's success rate is at least the
/// reference's (a tie counts); and for every study, the candidate's median closed-loop MOTA
/// and median phantom movers per scan against their goals.
#include <ostream>
#include <string>
#include <vector>

#include "bench/experiment/summary_stats.hpp"

namespace sidestep::bench {

/// Issue 12's goals for the tracked stack.
inline constexpr double kMotaGoal = 0.8;          ///< [1] median closed-loop MOTA on every study with movers
inline constexpr double kPhantomGoal = 0.05;      ///< [1/scan] median phantom_dynamic_per_scan on every study

struct ComparisonCount {
  int conditions = 0;         ///< conditions both methods ran
  int at_least = 0;           ///< of them, candidate successes / trials >= the reference's
  int studies_mota = 0, studies_mota_met = 0;        ///< studies with a median MOTA, and meeting kMotaGoal
  int studies_phantom = 0, studies_phantom_met = 0;  ///< studies with a phantom median, and meeting kPhantomGoal
};

/// Writes the section (nothing when no condition has both methods) and returns its counts.
ComparisonCount write_method_comparison(std::ostream& md, const std::vector<SummaryRow>& rows,
                                        const std::string& candidate, const std::string& reference);

}  // namespace sidestep::bench
