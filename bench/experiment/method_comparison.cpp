#include "bench/experiment/method_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sidestep::bench {

namespace {

const SummaryRow* find_row(const std::vector<SummaryRow>& rows, const SummaryRow& like, const std::string& method) {
  for (const auto& r : rows)
    if (r.experiment == like.experiment && r.condition == like.condition && r.method == method) return &r;
  return nullptr;
}

std::string rate(const SummaryRow& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%ld / %ld (%.1f %%)", r.successes, r.trials, 100.0 * r.success_rate);
  return buf;
}

std::string number(double v, const char* format) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

ComparisonCount write_method_comparison(std::ostream& md, const std::vector<SummaryRow>& rows,
                                        const std::string& candidate, const std::string& reference) {
  ComparisonCount count;
  std::ostringstream table, shortfalls;
  for (const auto& c : rows) {
    if (c.method != candidate || c.is_overall()) continue;
    const SummaryRow* b = find_row(rows, c, reference);
    if (!b || b->trials == 0 || c.trials == 0) continue;
    ++count.conditions;
    const bool ok = c.success_rate >= b->success_rate;  // the same seeds: a tie counts
    count.at_least += ok ? 1 : 0;
    if (!ok)
      shortfalls << "| " << c.experiment << " | " << (c.condition.empty() ? "-" : c.condition) << " | " << rate(c)
                 << " | " << rate(*b) << " |\n";
  }
  std::vector<std::string> studies;
  for (const auto& r : rows)
    if (r.method == candidate && std::find(studies.begin(), studies.end(), r.experiment) == studies.end())
      studies.push_back(r.experiment);
  for (const auto& study : studies) {
    // The study's median over its trials is not stored: the worst condition's median stands for it.
    double mota = NAN, phantom = NAN;
    for (const auto& r : rows) {
      if (r.experiment != study || r.method != candidate || r.is_overall()) continue;
      if (std::isfinite(r.median_mota)) mota = std::isfinite(mota) ? std::min(mota, r.median_mota) : r.median_mota;
      if (std::isfinite(r.median_phantom_dynamic_per_scan))
        phantom = std::isfinite(phantom) ? std::max(phantom, r.median_phantom_dynamic_per_scan)
                                         : r.median_phantom_dynamic_per_scan;
    }
    if (std::isfinite(mota)) {
      ++count.studies_mota;
      count.studies_mota_met += mota >= kMotaGoal ? 1 : 0;
    }
    if (std::isfinite(phantom)) {
      ++count.studies_phantom;
      count.studies_phantom_met += phantom <= kPhantomGoal ? 1 : 0;
    }
    table << "| " << study << " | " << number(mota, "%.2f") << (std::isfinite(mota) && mota < kMotaGoal ? " (below)" : "")
          << " | " << number(phantom, "%.3f") << (std::isfinite(phantom) && phantom > kPhantomGoal ? " (above)" : "")
          << " |\n";
  }
  if (count.conditions == 0) return count;
  md << "\n## " << candidate << " against " << reference << "\n\n";
  md << "- success rate at least the " << reference << "'s (same seeds, a tie counts): " << count.at_least << " of "
     << count.conditions << " conditions run by both\n";
  md << "- median closed-loop MOTA >= " << kMotaGoal << " (worst condition of each study): " << count.studies_mota_met
     << " of " << count.studies_mota << " studies with movers\n";
  md << "- median phantom movers per scan <= " << kPhantomGoal << " (worst condition): " << count.studies_phantom_met
     << " of " << count.studies_phantom << " studies\n";
  if (count.at_least < count.conditions)
    md << "\nConditions where " << candidate << " succeeds less often:\n\n| study | condition | " << candidate << " | "
       << reference << " |\n|---|---|---:|---:|\n"
       << shortfalls.str();
  md << "\nPer study, " << candidate << "'s worst condition:\n\n| study | median MOTA | median phantom movers / scan |\n"
        "|---|---:|---:|\n"
     << table.str();
  return count;
}

}  // namespace sidestep::bench
