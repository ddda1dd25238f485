#pragma once
/// Section III-B-1: hierarchical data association between old obstacles (tracks predicted
/// to the current stamp) and new obstacles (this scan's circles).
#include <utility>
#include <vector>

#include "tracker/components.hpp"
#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// One old -> new pairing with its distance sqrt(d_pos^2 + d_radius^2) [m].
struct Correspondence {
  int old_index = -1;
  int new_index = -1;
  double distance = 0.0;
};

/// III-B-1a. M_{n->o}[j]: the nearest old obstacle of new obstacle j, M_{o->n}[i]: the
/// nearest new obstacle of old obstacle i (-1: none passes the gates), M_r: their union
/// after T_max, ordered by (old, new).
struct CoarseAssociation {
  std::vector<int> new_to_old;
  std::vector<int> old_to_new;
  std::vector<Correspondence> m_r;
};

/// Global nearest neighbour in both directions. A pair is a candidate when the position
/// distance is < position_threshold (5), the radius distance is < radius_threshold (3) and
/// - with GateVariant::motion_gate, the position distance is <= max_speed * (stamp -
///   last_hit_stamp) + gate_slack;
/// - with GateVariant::mahalanobis, e^T S^-1 e <= innovation_gate, where e is the position
///   innovation and S the predicted x-y covariance plus position_std^2 I (Kalman params).
/// Nearest by sqrt(d_pos^2 + d_r^2); T_max (5) removes correspondences farther than that.
/// Ties go to the lower index. Radii are true radii. Tracks must be predicted to `stamp`.
CoarseAssociation coarse_association(const std::vector<Track>& old_obstacles, const std::vector<Circle>& new_obstacles,
                                     double stamp, const TrackerParams& params);

/// coarse_association's and fine_association's intermediate results, kept between scans so
/// that their storage is reused (the Tracker's path).
struct AssociationWorkspace {
  /// What the gates read of one new obstacle, copied out so that the window scans an array.
  struct GateInput {
    double x, y, true_radius;
    int index;  ///< in news
  };
  /// The gated pairs of each old obstacle: new indices ascending, with their distances.
  struct Candidates {
    std::vector<int> offset;  ///< old i's pairs are [offset[i], offset[i + 1])
    std::vector<int> new_index;
    std::vector<double> distance;
  };
  std::vector<GateInput> by_x;
  Candidates pairs;
  std::vector<std::pair<int, double>> found;
  std::vector<double> best_of_new;
  Components components{0};
  std::vector<std::pair<int, int>> by_root;
  std::vector<bool> old_seen, new_seen, old_used;
  std::vector<Correspondence> edges, taken;
  std::vector<int> olds, news, partner_of_new;
};
/// coarse_association into `out`, with `ws` as scratch (both reused).
void coarse_association(const std::vector<Track>& old_obstacles, const std::vector<Circle>& new_obstacles, double stamp,
                        const TrackerParams& params, CoarseAssociation& out, AssociationWorkspace& ws);

/// e^T S^-1 e for the position innovation e = (c - predicted centre) of track t, with
/// S = P_xy + position_std^2 I [-]. Infinite when S is not positive definite.
double squared_mahalanobis(const Track& t, const Vec2& c, const TrackerParams::Kalman& p);

/// One new obstacle that matches several old ones (III-B-1b, end of III-B-2).
struct Fusion {
  std::vector<int> olds;
  int new_index = -1;
};
/// One old obstacle that matches several new ones; `news` nearest first.
struct Fission {
  int old_index = -1;
  std::vector<int> news;
};

/// III-B-1b: the correspondence type of every obstacle.
struct FineAssociation {
  std::vector<Correspondence> one_to_one;
  std::vector<Fusion> fusions;
  std::vector<Fission> fissions;
  std::vector<int> unmatched_new;  ///< start tentative tracks
  std::vector<int> unmatched_old;  ///< coast
};

/// Splits M_r into connected components. 1 old + 1 new: one_to_one; k olds + 1 new: fusion;
/// 1 old + m news: fission. A component with several of both (ours; the paper does not say)
/// is paired greedily by ascending distance; each new left over joins the fission of its
/// nearest old in M_r, and olds left over coast.
FineAssociation fine_association(const CoarseAssociation& coarse, int n_old, int n_new);
/// fine_association into `out`, with `ws` as scratch (both reused).
void fine_association(const CoarseAssociation& coarse, int n_old, int n_new, FineAssociation& out,
                      AssociationWorkspace& ws);

}  // namespace sidestep::tracker
