#include "tracker/association.hpp"

#include "tracker/components.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sidestep::tracker {

namespace {

/// S = P_xy + position_std^2 I of one track (squared_mahalanobis), computed once per track.
struct Innovation {
  double sxx, syy, sxy, det;
};

Innovation innovation_covariance(const Track& t, const TrackerParams::Kalman& p) {
  const auto& P = t.kf.P;
  const double r2 = p.position_std * p.position_std;
  const double sxx = P(0, 0) + r2, syy = P(2, 2) + r2, sxy = 0.5 * (P(0, 2) + P(2, 0));
  return Innovation{sxx, syy, sxy, sxx * syy - sxy * sxy};
}

/// e^T S^-1 e for e = (ex, ey).
double squared_mahalanobis(const Innovation& s, double ex, double ey) {
  if (!(s.sxx > 0.0) || !(s.det > 0.0)) return std::numeric_limits<double>::infinity();
  return (s.syy * ex * ex - 2.0 * s.sxy * ex * ey + s.sxx * ey * ey) / s.det;
}

}  // namespace

double squared_mahalanobis(const Track& t, const Vec2& c, const TrackerParams::Kalman& p) {
  const auto& x = t.kf.x;
  return squared_mahalanobis(innovation_covariance(t, p), c.x() - x(0), c.y() - x(2));
}

namespace {

using Candidates = AssociationWorkspace::Candidates;
using GateInput = AssociationWorkspace::GateInput;

/// What the gates read of one old obstacle, in locals for the scan over its window.
struct OldGate {
  double x, y, true_radius;  ///< the prediction
  double motion_gate;        ///< [m] GateVariant::motion_gate
  Innovation s;              ///< GateVariant::mahalanobis
};

/// The distance of the pair (old o, new c) when it passes every gate, else infinity.
double gated_distance(const OldGate& o, const GateInput& c, const TrackerParams::Association& p) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // The gates in order of cost; a pair fails the same gates as in any order. hypot(a, b)
  // >= |a| (faithful rounding), so an axis offset at the threshold fails the position gate.
  const double d_r = std::abs(c.true_radius - o.true_radius);
  if (!(d_r < p.radius_threshold)) return inf;
  const double ex = c.x - o.x, ey = c.y - o.y;
  if (!(std::abs(ex) < p.position_threshold) || !(std::abs(ey) < p.position_threshold)) return inf;
  if (p.gate == GateVariant::mahalanobis && !(squared_mahalanobis(o.s, ex, ey) <= p.innovation_gate))
    return inf;
  const double d_pos = std::hypot(ex, ey);
  if (!(d_pos < p.position_threshold)) return inf;
  if (p.gate == GateVariant::motion_gate && d_pos > o.motion_gate) return inf;
  return std::hypot(d_pos, d_r);
}

/// [m] how far in x a new obstacle may lie from old one `o` and pass the gates: position_threshold,
/// and with the Mahalanobis gate sqrt(innovation_gate sxx) (1 + 1e-6) when S is well enough
/// conditioned (det >= sxx syy / 2, sxx and syy within 1e+-100): e^T S^-1 e >= ex^2 / sxx, and
/// there the computed form is within 30 ulps of it, so a new one farther in x fails the gate
/// (a square that overflows gives inf or NaN, which fail it too).
double x_reach(const OldGate& o, const TrackerParams::Association& p) {
  if (p.gate != GateVariant::mahalanobis) return p.position_threshold;
  const Innovation& s = o.s;
  const auto moderate = [](double v) { return v > 1e-100 && v < 1e100; };
  if (!moderate(s.sxx) || !moderate(s.syy) || !(s.det >= 0.5 * s.sxx * s.syy) || !(p.innovation_gate >= 0.0))
    return p.position_threshold;
  return std::min(p.position_threshold, std::sqrt(p.innovation_gate * s.sxx) * (1.0 + 1e-6));
}

/// Every pair that passes the gates. Only news whose x lies within a slightly widened
/// x_reach of the old one's are tested (news sorted by x); the gates themselves decide, so
/// the result is that of testing every pair.
void gated_pairs(const std::vector<Track>& olds, const std::vector<Circle>& news, double stamp,
                 const TrackerParams& params, AssociationWorkspace& ws) {
  const TrackerParams::Association& p = params.association;
  std::vector<GateInput>& by_x = ws.by_x;
  by_x.resize(news.size());  // every entry written
  for (std::size_t j = 0; j < news.size(); ++j)
    by_x[j] = GateInput{news[j].center.x(), news[j].center.y(), news[j].true_radius, static_cast<int>(j)};
  constexpr std::size_t kSortFrom = 16;  // [news] ours: below, testing every pair is cheaper than sorting
  const bool by_range = news.size() >= kSortFrom &&
                        std::all_of(news.begin(), news.end(), [](const Circle& c) { return std::isfinite(c.center.x()); });
  if (by_range) std::sort(by_x.begin(), by_x.end(), [](const GateInput& a, const GateInput& b) { return a.x < b.x; });
  Candidates& out = ws.pairs;
  out.offset.clear();
  out.new_index.clear();
  out.distance.clear();
  out.offset.reserve(olds.size() + 1);
  out.offset.push_back(0);
  out.new_index.reserve(olds.size() + news.size());  // a guess that usually holds: about one pair each
  out.distance.reserve(olds.size() + news.size());
  std::vector<std::pair<int, double>>& found = ws.found;
  found.reserve(news.size());
  for (const Track& t : olds) {
    const double x = t.kf.x(0);
    const double since_hit = std::max(0.0, stamp - t.last_hit_stamp);
    const OldGate o{x, t.kf.x(2), t.kf.x(4), p.max_speed * since_hit + p.gate_slack,
                    innovation_covariance(t, params.kalman)};
    auto first = by_x.cbegin(), last = by_x.cend();
    if (by_range && std::isfinite(x)) {
      const double reach = x_reach(o, p) * (1.0 + 1e-9) + 1e-9;  // covers the rounding of c.x - x
      first = std::lower_bound(by_x.cbegin(), by_x.cend(), x - reach, [](const GateInput& c, double v) { return c.x < v; });
      last = std::upper_bound(first, by_x.cend(), x + reach, [](double v, const GateInput& c) { return v < c.x; });
    }
    const TrackerParams::Association gates = p;  // a local copy: found's stores cannot alias it
    found.clear();
    for (auto it = first; it != last; ++it) {
      const double d = gated_distance(o, *it, gates);
      if (d < std::numeric_limits<double>::infinity()) found.emplace_back(it->index, d);
    }
    std::sort(found.begin(), found.end());  // indices are distinct: by index
    for (const auto& [j, d] : found) {
      out.new_index.push_back(j);
      out.distance.push_back(d);
    }
    out.offset.push_back(static_cast<int>(out.new_index.size()));
  }
}

}  // namespace

CoarseAssociation coarse_association(const std::vector<Track>& old_obstacles, const std::vector<Circle>& new_obstacles,
                                     double stamp, const TrackerParams& params) {
  CoarseAssociation out;
  AssociationWorkspace ws;
  coarse_association(old_obstacles, new_obstacles, stamp, params, out, ws);
  return out;
}

void coarse_association(const std::vector<Track>& old_obstacles, const std::vector<Circle>& new_obstacles, double stamp,
                        const TrackerParams& params, CoarseAssociation& out, AssociationWorkspace& ws) {
  const double t_max = params.association.t_max;
  const int n_old = static_cast<int>(old_obstacles.size());
  const int n_new = static_cast<int>(new_obstacles.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  gated_pairs(old_obstacles, new_obstacles, stamp, params, ws);
  const Candidates& pairs = ws.pairs;
  const auto pairs_of = [&](int i) {
    return std::pair<int, int>(pairs.offset[static_cast<std::size_t>(i)], pairs.offset[static_cast<std::size_t>(i) + 1]);
  };
  // Nearest both ways, scanning in ascending index so ties go to the lower one.
  out.new_to_old.assign(static_cast<std::size_t>(n_new), -1);
  out.old_to_new.assign(static_cast<std::size_t>(n_old), -1);
  std::vector<double>& best_of_new = ws.best_of_new;
  best_of_new.assign(static_cast<std::size_t>(n_new), inf);
  out.m_r.clear();
  out.m_r.reserve(static_cast<std::size_t>(n_old + n_new));  // each pair is some old's or some new's nearest
  for (int i = 0; i < n_old; ++i) {
    double best = inf;
    const auto [begin, end] = pairs_of(i);
    for (int k = begin; k < end; ++k) {
      const int j = pairs.new_index[static_cast<std::size_t>(k)];
      const double c = pairs.distance[static_cast<std::size_t>(k)];
      if (c > t_max) continue;
      if (c < best) {
        best = c;
        out.old_to_new[static_cast<std::size_t>(i)] = j;
      }
      if (c < best_of_new[static_cast<std::size_t>(j)]) {
        best_of_new[static_cast<std::size_t>(j)] = c;
        out.new_to_old[static_cast<std::size_t>(j)] = i;
      }
    }
  }
  for (int i = 0; i < n_old; ++i) {
    const auto [begin, end] = pairs_of(i);
    for (int k = begin; k < end; ++k) {
      const int j = pairs.new_index[static_cast<std::size_t>(k)];
      if (out.old_to_new[static_cast<std::size_t>(i)] == j || out.new_to_old[static_cast<std::size_t>(j)] == i)
        out.m_r.push_back(Correspondence{i, j, pairs.distance[static_cast<std::size_t>(k)]});
    }
  }
}

namespace {

bool closer(const Correspondence& a, const Correspondence& b) {
  if (a.distance != b.distance) return a.distance < b.distance;
  if (a.old_index != b.old_index) return a.old_index < b.old_index;
  return a.new_index < b.new_index;
}

}  // namespace

FineAssociation fine_association(const CoarseAssociation& coarse, int n_old, int n_new) {
  FineAssociation out;
  AssociationWorkspace ws;
  fine_association(coarse, n_old, n_new, out, ws);
  return out;
}

void fine_association(const CoarseAssociation& coarse, int n_old, int n_new, FineAssociation& out,
                      AssociationWorkspace& ws) {
  out.one_to_one.clear();
  out.fusions.clear();
  out.fissions.clear();
  out.unmatched_new.clear();
  out.unmatched_old.clear();
  out.one_to_one.reserve(static_cast<std::size_t>(n_new));  // at most one pair per new, none per left-out old
  out.unmatched_old.reserve(static_cast<std::size_t>(n_old));
  out.unmatched_new.reserve(static_cast<std::size_t>(n_new));
  // Union-find over olds [0, n_old) and news [n_old, n_old + n_new); a root is its
  // component's smallest old index.
  Components& components = ws.components;
  components.reset(n_old + n_new);
  for (const Correspondence& c : coarse.m_r) components.join(c.old_index, n_old + c.new_index);
  // The edges of each component in M_r's order, components by ascending root.
  std::vector<std::pair<int, int>>& by_root = ws.by_root;  // (root, edge index)
  by_root.clear();
  by_root.reserve(coarse.m_r.size());
  for (std::size_t e = 0; e < coarse.m_r.size(); ++e)
    by_root.emplace_back(components.root(coarse.m_r[e].old_index), static_cast<int>(e));
  std::sort(by_root.begin(), by_root.end());

  std::vector<bool>& old_seen = ws.old_seen;
  std::vector<bool>& new_seen = ws.new_seen;
  old_seen.assign(static_cast<std::size_t>(n_old), false);
  new_seen.assign(static_cast<std::size_t>(n_new), false);
  std::vector<Correspondence>& edges = ws.edges;
  std::vector<int>& olds = ws.olds;
  std::vector<int>& news = ws.news;
  std::vector<int>& partner_of_new = ws.partner_of_new;  // several of both: the old each new is paired with
  std::vector<Correspondence>& taken = ws.taken;         // several of both: the pairs kept, in the order taken
  std::vector<bool>& old_used = ws.old_used;
  partner_of_new.clear();  // sized (all -1) when a component with several of both needs them
  old_used.clear();
  for (std::size_t first = 0; first < by_root.size();) {
    std::size_t last = first;
    edges.clear();
    olds.clear();
    news.clear();
    for (; last < by_root.size() && by_root[last].first == by_root[first].first; ++last) {
      const Correspondence& c = coarse.m_r[static_cast<std::size_t>(by_root[last].second)];
      edges.push_back(c);
      if (!old_seen[static_cast<std::size_t>(c.old_index)]) olds.push_back(c.old_index);
      if (!new_seen[static_cast<std::size_t>(c.new_index)]) news.push_back(c.new_index);
      old_seen[static_cast<std::size_t>(c.old_index)] = true;
      new_seen[static_cast<std::size_t>(c.new_index)] = true;
    }
    first = last;
    std::sort(olds.begin(), olds.end());
    std::sort(edges.begin(), edges.end(), closer);
    if (olds.size() == 1 && news.size() == 1) {
      out.one_to_one.push_back(edges.front());
    } else if (news.size() == 1) {
      out.fusions.push_back(Fusion{olds, news.front()});
    } else if (olds.size() == 1) {
      Fission f{olds.front(), {}};
      for (const Correspondence& c : edges) f.news.push_back(c.new_index);
      out.fissions.push_back(std::move(f));
    } else {
      // Several of both: greedy one-to-one, then leftover news join their nearest old.
      partner_of_new.resize(static_cast<std::size_t>(n_new), -1);
      old_used.resize(static_cast<std::size_t>(n_old), false);
      taken.clear();
      for (const Correspondence& c : edges) {
        if (old_used[static_cast<std::size_t>(c.old_index)] || partner_of_new[static_cast<std::size_t>(c.new_index)] >= 0) continue;
        old_used[static_cast<std::size_t>(c.old_index)] = true;
        partner_of_new[static_cast<std::size_t>(c.new_index)] = c.old_index;
        taken.push_back(c);
      }
      for (const Correspondence& c : edges) {  // ascending: the first edge of a new is its nearest
        if (partner_of_new[static_cast<std::size_t>(c.new_index)] >= 0) continue;
        partner_of_new[static_cast<std::size_t>(c.new_index)] = c.old_index;
        taken.push_back(c);
      }
      for (int o : olds) {
        const auto of_o = [o](const Correspondence& c) { return c.old_index == o; };
        const auto n_taken = std::count_if(taken.begin(), taken.end(), of_o);
        if (n_taken == 0) {
          out.unmatched_old.push_back(o);
        } else if (n_taken == 1) {
          out.one_to_one.push_back(*std::find_if(taken.begin(), taken.end(), of_o));
        } else {
          Fission f{o, {}};
          for (const Correspondence& c : taken)
            if (of_o(c)) f.news.push_back(c.new_index);
          out.fissions.push_back(std::move(f));
        }
      }
      for (int o : olds) old_used[static_cast<std::size_t>(o)] = false;
      for (int j : news) partner_of_new[static_cast<std::size_t>(j)] = -1;
    }
  }
  for (int i = 0; i < n_old; ++i)
    if (!old_seen[static_cast<std::size_t>(i)]) out.unmatched_old.push_back(i);
  for (int j = 0; j < n_new; ++j)
    if (!new_seen[static_cast<std::size_t>(j)]) out.unmatched_new.push_back(j);
  std::sort(out.unmatched_old.begin(), out.unmatched_old.end());
}

}  // namespace sidestep::tracker
