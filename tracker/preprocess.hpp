#pragma once
/// Section III-A-1: range filter, the 3x3 spatio-temporal median of eq. (2), and the
/// point-cloud blocks (maximal runs of valid beams, Fig. 2(a)).
#include <cstddef>
#include <vector>

#include "core/scan.hpp"
#include "tracker/isa.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// Range filter (III-A-1): NaN, +-inf, values below range_min and above range_max become
/// 0, the paper's "invalid". Valid ranges pass unchanged.
std::vector<double> range_filter(const Scan& scan);
/// range_filter into `out` (resized; its storage reused: the pipeline's path, no allocation),
/// its loop built for `isa` (one cpu_supports; every Isa gives the same bits).
void range_filter(const Scan& scan, std::vector<double>& out, Isa isa = fastest_isa());

/// Eq. (2): per beam i, the median of beams i-1..i+1 of up to three range rows (already
/// range-filtered, equal length). The median is symmetric in its rows: pass scans
/// t-1, t, t+1 for the paper's centred filter, or t-2, t-1, t for the causal variant.
/// A null row is missing (start of a sequence), as are beams beyond either end.
/// Invalid neighbours (0) vote for "invalid": with n available entries of which v are
/// valid, the output is the median of the v valid ones when 2v > n (lower middle for
/// even v, so the output is always a measured range), and 0 otherwise.
std::vector<double> median_filter(const std::vector<double>* row_a, const std::vector<double>& row_b,
                                  const std::vector<double>* row_c);
/// median_filter into `out`, with `columns` as scratch (both resized; their storage reused), the
/// one-row loop built for `isa` (one cpu_supports; every Isa gives the same bits).
void median_filter(const std::vector<double>* row_a, const std::vector<double>& row_b, const std::vector<double>* row_c,
                   std::vector<double>& out, std::vector<double>& columns, Isa isa = fastest_isa());

/// Every beam's angle (angle_min + i angle_increment) and its cos/sin, computed once per scan geometry.
struct BeamTable {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  std::vector<double> angle;
  std::vector<double> cos;
  std::vector<double> sin;

  bool matches(double a_min, double a_inc, std::size_t n) const {
    return cos.size() == n && angle_min == a_min && angle_increment == a_inc;
  }
};
BeamTable make_beam_table(double angle_min, double angle_increment, std::size_t n);

/// Fig. 2(a): blocks start where R_{i-1} = 0 and R_i != 0, and end where R_i != 0 and
/// R_{i+1} = 0. Points are in the sensor frame.
std::vector<Block> find_blocks(const std::vector<double>& ranges, const BeamTable& beams);

}  // namespace sidestep::tracker
