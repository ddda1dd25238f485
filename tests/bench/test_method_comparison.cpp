// Tests of summary.md's proposed-against-baseline section (bench/experiment/method_comparison.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "bench/experiment/method_comparison.hpp"

using namespace sidestep::bench;

namespace {

SummaryRow row(const std::string& study, const std::string& method, const std::string& condition, long successes,
               double mota, double phantom) {
  SummaryRow r;
  r.experiment = study;
  r.method = method;
  r.condition = condition;
  r.trials = 50;
  r.successes = successes;
  r.success_rate = successes / 50.0;
  r.median_mota = mota;
  r.median_phantom_dynamic_per_scan = phantom;
  return r;
}

}  // namespace

TEST_CASE("method_comparison counts conditions at least the reference, ties included, and the goals") {
  const std::vector<SummaryRow> rows{
      // crowd: 47 < 49 (a shortfall); MOTA 0.67 below 0.8, phantom 0.054 above 0.05.
      row("crowd", "proposed", "", 47, 0.67, 0.054), row("crowd", "baseline", "", 49, NAN, NAN),
      // headon: 50 = 50 (tie counts) and 50 > 20; the worst MOTA (0.85) meets the goal.
      row("headon", "proposed", "speed=0.4", 50, 0.95, 0.0), row("headon", "proposed", "speed=1.2", 50, 0.85, 0.0),
      row("headon", "baseline", "speed=0.4", 50, NAN, NAN), row("headon", "baseline", "speed=1.2", 20, NAN, NAN),
      // zshape3: proposed only, no movers (MOTA n/a), phantom 0.
      row("zshape3", "proposed", "", 50, NAN, 0.0)};
  std::ostringstream md;
  const ComparisonCount c = write_method_comparison(md, rows, "proposed", "baseline");
  CHECK(c.conditions == 3);
  CHECK(c.at_least == 2);
  CHECK(c.studies_mota == 2);
  CHECK(c.studies_mota_met == 1);
  CHECK(c.studies_phantom == 3);
  CHECK(c.studies_phantom_met == 2);
  CHECK(md.str().find("| crowd | - | 47 / 50 (94.0 %) | 49 / 50 (98.0 %) |") != std::string::npos);
  CHECK(md.str().find("| headon | 0.85 | 0.000 |") != std::string::npos);
  // Without the reference method there is nothing to compare: no section.
  std::ostringstream none;
  CHECK(write_method_comparison(none, {rows.back()}, "proposed", "baseline").conditions == 0);
  CHECK(none.str().empty());
}
