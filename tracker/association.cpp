#include "tracker/association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sidestep::tracker {

double squared_mahalanobis(const Track& t, const Vec2& c, const TrackerParams::Kalman& p) {
  const auto& x = t.kf.x;
  const auto& P = t.kf.P;
  const double r2 = p.position_std * p.position_std;
  const double sxx = P(0, 0) + r2, syy = P(2, 2) + r2, sxy = 0.5 * (P(0, 2) + P(2, 0));
  const double det = sxx * syy - sxy * sxy;
  if (!(sxx > 0.0) || !(det > 0.0)) return std::numeric_limits<double>::infinity();
  const double ex = c.x() - x(0), ey = c.y() - x(2);
  return (syy * ex * ex - 2.0 * sxy * ex * ey + sxx * ey * ey) / det;
}

CoarseAssociation coarse_association(const std::vector<Track>& old_obstacles, const std::vector<Circle>& new_obstacles,
                                     double stamp, const TrackerParams& params) {
  const TrackerParams::Association& p = params.association;
  const int n_old = static_cast<int>(old_obstacles.size());
  const int n_new = static_cast<int>(new_obstacles.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<std::size_t>(n_old) * static_cast<std::size_t>(n_new), inf);
  for (int i = 0; i < n_old; ++i) {
    const auto& x = old_obstacles[static_cast<std::size_t>(i)].kf.x;
    const double since_hit = std::max(0.0, stamp - old_obstacles[static_cast<std::size_t>(i)].last_hit_stamp);
    const double motion_gate = p.max_speed * since_hit + p.gate_slack;
    for (int j = 0; j < n_new; ++j) {
      const Circle& c = new_obstacles[static_cast<std::size_t>(j)];
      // The gates in order of cost; a pair fails the same gates as in any order. hypot(a, b)
      // >= |a| (faithful rounding), so an axis offset at the threshold fails the position gate.
      const double d_r = std::abs(c.true_radius - x(4));
      if (!(d_r < p.radius_threshold)) continue;
      const double ex = c.center.x() - x(0), ey = c.center.y() - x(2);
      if (!(std::abs(ex) < p.position_threshold) || !(std::abs(ey) < p.position_threshold)) continue;
      if (p.gate == GateVariant::mahalanobis &&
          !(squared_mahalanobis(old_obstacles[static_cast<std::size_t>(i)], c.center, params.kalman) <= p.innovation_gate))
        continue;
      const double d_pos = std::hypot(ex, ey);
      if (!(d_pos < p.position_threshold)) continue;
      if (p.gate == GateVariant::motion_gate && d_pos > motion_gate) continue;
      cost[static_cast<std::size_t>(i) * n_new + j] = std::hypot(d_pos, d_r);
    }
  }
  CoarseAssociation out;
  out.new_to_old.assign(static_cast<std::size_t>(n_new), -1);
  out.old_to_new.assign(static_cast<std::size_t>(n_old), -1);
  for (int i = 0; i < n_old; ++i) {
    double best = inf;
    for (int j = 0; j < n_new; ++j) {
      const double c = cost[static_cast<std::size_t>(i) * n_new + j];
      if (c < best && c <= p.t_max) {
        best = c;
        out.old_to_new[static_cast<std::size_t>(i)] = j;
      }
    }
  }
  for (int j = 0; j < n_new; ++j) {
    double best = inf;
    for (int i = 0; i < n_old; ++i) {
      const double c = cost[static_cast<std::size_t>(i) * n_new + j];
      if (c < best && c <= p.t_max) {
        best = c;
        out.new_to_old[static_cast<std::size_t>(j)] = i;
      }
    }
  }
  for (int i = 0; i < n_old; ++i) {
    for (int j = 0; j < n_new; ++j) {
      if (out.old_to_new[static_cast<std::size_t>(i)] == j || out.new_to_old[static_cast<std::size_t>(j)] == i)
        out.m_r.push_back(Correspondence{i, j, cost[static_cast<std::size_t>(i) * n_new + j]});
    }
  }
  return out;
}

namespace {

int find_root(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    a = parent[static_cast<std::size_t>(a)];
  }
  return a;
}

bool closer(const Correspondence& a, const Correspondence& b) {
  if (a.distance != b.distance) return a.distance < b.distance;
  if (a.old_index != b.old_index) return a.old_index < b.old_index;
  return a.new_index < b.new_index;
}

}  // namespace

FineAssociation fine_association(const CoarseAssociation& coarse, int n_old, int n_new) {
  FineAssociation out;
  // Union-find over olds [0, n_old) and news [n_old, n_old + n_new).
  std::vector<int> parent(static_cast<std::size_t>(n_old + n_new));
  std::iota(parent.begin(), parent.end(), 0);
  for (const Correspondence& c : coarse.m_r) {
    const int a = find_root(parent, c.old_index);
    const int b = find_root(parent, n_old + c.new_index);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<std::vector<Correspondence>> by_root(parent.size());
  for (const Correspondence& c : coarse.m_r) by_root[static_cast<std::size_t>(find_root(parent, c.old_index))].push_back(c);

  std::vector<bool> old_seen(static_cast<std::size_t>(n_old), false), new_seen(static_cast<std::size_t>(n_new), false);
  for (auto& edges : by_root) {
    if (edges.empty()) continue;
    std::vector<int> olds, news;
    for (const Correspondence& c : edges) {
      if (!old_seen[static_cast<std::size_t>(c.old_index)]) olds.push_back(c.old_index);
      if (!new_seen[static_cast<std::size_t>(c.new_index)]) news.push_back(c.new_index);
      old_seen[static_cast<std::size_t>(c.old_index)] = true;
      new_seen[static_cast<std::size_t>(c.new_index)] = true;
    }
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
      std::vector<int> partner_of_new(static_cast<std::size_t>(n_new), -1);
      std::vector<std::vector<Correspondence>> taken(static_cast<std::size_t>(n_old));
      std::vector<bool> old_used(static_cast<std::size_t>(n_old), false);
      for (const Correspondence& c : edges) {
        if (old_used[static_cast<std::size_t>(c.old_index)] || partner_of_new[static_cast<std::size_t>(c.new_index)] >= 0) continue;
        old_used[static_cast<std::size_t>(c.old_index)] = true;
        partner_of_new[static_cast<std::size_t>(c.new_index)] = c.old_index;
        taken[static_cast<std::size_t>(c.old_index)].push_back(c);
      }
      for (const Correspondence& c : edges) {  // ascending: the first edge of a new is its nearest
        if (partner_of_new[static_cast<std::size_t>(c.new_index)] >= 0) continue;
        partner_of_new[static_cast<std::size_t>(c.new_index)] = c.old_index;
        taken[static_cast<std::size_t>(c.old_index)].push_back(c);
      }
      for (int o : olds) {
        const auto& t = taken[static_cast<std::size_t>(o)];
        if (t.empty()) {
          out.unmatched_old.push_back(o);
        } else if (t.size() == 1) {
          out.one_to_one.push_back(t.front());
        } else {
          Fission f{o, {}};
          for (const Correspondence& c : t) f.news.push_back(c.new_index);
          out.fissions.push_back(std::move(f));
        }
      }
    }
  }
  for (int i = 0; i < n_old; ++i)
    if (!old_seen[static_cast<std::size_t>(i)]) out.unmatched_old.push_back(i);
  for (int j = 0; j < n_new; ++j)
    if (!new_seen[static_cast<std::size_t>(j)]) out.unmatched_new.push_back(j);
  std::sort(out.unmatched_old.begin(), out.unmatched_old.end());
  return out;
}

}  // namespace sidestep::tracker
