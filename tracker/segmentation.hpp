#pragma once
/// Section III-A-2: segmentation (eq. 3-4) and merging with compensated points (eq. 5).
#include <vector>

#include "tracker/isa.hpp"
#include "tracker/params.hpp"
#include "tracker/preprocess.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// Blocks to the compact form and back (copies; empty blocks stay empty runs).
PointRuns to_point_runs(const std::vector<Block>& blocks);
std::vector<Block> to_blocks(const PointRuns& runs);

/// Eq. (3): distance between consecutive returns R_i, R_{i+1} that are d_alpha apart.
double beam_gap(double r_i, double r_next, double d_alpha);

/// Eq. (4): the dynamic amplification factor k for the pair (R_i, R_{i+1}).
/// Mean range <= T_d: k = k_near (0.15). Beyond T_d:
///  - printed: k = W R_i R_{i+1} / (100 (R_i + R_{i+1}))  (W = 0.354, R = 20 m: k = 0.0354)
///  - growing: k = k_near * mean / T_d                   (R = 20 m: k = 0.30)
double amplification_factor(double r_i, double r_next, const TrackerParams::Segmentation& p);

/// Eq. (3)-(4): splits each block between i and i+1 where beam_gap > k W.
std::vector<Block> segment(std::vector<Block> blocks, double angle_increment,
                           const TrackerParams::Segmentation& p);

/// find_blocks followed by segment in one pass over the beams, in the compact form, without
/// building and then copying the unsplit blocks: to_blocks of it equals
/// segment(find_blocks(ranges, beams), angle_increment, p) (tested). The pipeline's path; the
/// two stages stay separate functions for their own tests.
PointRuns find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                              const TrackerParams::Segmentation& p);
/// find_segmented_runs into `out` (its storage reused: no allocation once warm), the per-beam
/// loop built for `isa` (one cpu_supports; every Isa gives the same bits).
void find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                         const TrackerParams::Segmentation& p, PointRuns& out, Isa isa = fastest_isa());

/// Eq. (5) and Fig. 2(c): merges angularly adjacent blocks whose end-to-start gap L is
/// below W. N = round(L / d_aver): N - 1 points are compensated between p and q, where d_aver is the mean
/// spacing of adjacent points in both blocks (earlier compensated gaps included); point i (1..N-1) gets R_i = R_p + i (R_q - R_p) / N
/// at the angle interpolated the same way. Blocks left with fewer than min_block_points
/// points are dropped afterwards.
std::vector<Block> merge_blocks(const std::vector<Block>& blocks, const TrackerParams::Segmentation& p);
/// merge_blocks in the compact form (the pipeline's path; merge_blocks calls it).
PointRuns merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p);
/// merge_runs into `out` (its storage reused; `out` must not be `in`).
void merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p, PointRuns& out);
/// find_segmented_runs and merge_runs in one pass into `out` (its storage reused), without the
/// segmented copy of every point: the same runs and bits as merge_runs of find_segmented_runs
/// (tested). The pipeline's path. The per-beam loop is built for `isa` (as find_segmented_runs).
void segment_and_merge(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                       const TrackerParams::Segmentation& p, PointRuns& out, Isa isa = fastest_isa());

}  // namespace sidestep::tracker
