// File: relax_chambers.cpp
#include "core/chamber/relax_chambers.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/chamber/template_patterns.h"
#include "core/geom/compass_search.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// Star of a node: its incident triangles.
std::vector<std::vector<int>> stars_of(const ChamberMesh& m) {
  std::vector<std::vector<int>> stars(m.points.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int v : m.triangles[t]) stars[v].push_back(static_cast<int>(t));
  return stars;
}

// How far each node may move from where the advance put it: face points
// not at all; nodes on free edges (the chambers' fronts) a small share of
// their edge length, so the clearance gap left for the residual stays open;
// interior nodes freely (their star keeps them inside the cluster).
std::vector<double> move_limits(const ChamberMesh& m, const std::vector<char>& frozen, double front_share) {
  std::vector<double> limit(m.points.size(), INFINITY);
  for (int v = 0; v < m.domain_points && v < static_cast<int>(limit.size()); ++v) limit[v] = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (frozen[m.chamber_of[t]])
      for (int v : m.triangles[t]) limit[v] = 0;
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (const auto& [e, n] : uses)
    if (n == 1) {
      const double cap = front_share * (m.points[e.first] - m.points[e.second]).norm();
      limit[e.first] = std::min(limit[e.first], cap), limit[e.second] = std::min(limit[e.second], cap);
    }
  return limit;
}

struct StarQuality {
  double worst = 180;     // smallest angle over the star, degrees
  double deviation = 0;   // sum of (60° − smallest angle) over the star
  int good = 0;           // triangles whose smallest angle is >= 50°
  double shortfall = 0;   // sum of squared (52° − smallest angle) where positive
  bool valid = true;
};

// Below this smallest angle a move may never take a triangle; above it, a
// move may lower the worst angle if more triangles reach 50°.
constexpr double kFloorDeg = 40.0;

bool better(const StarQuality& after, const StarQuality& before) {
  if (!after.valid || after.worst < std::min(before.worst, kFloorDeg) - 1e-9) return false;
  if (after.good != before.good) return after.good > before.good;
  return after.worst >= before.worst - 1e-9 && after.deviation < before.deviation - 1e-9;
}

StarQuality quality(const ChamberMesh& m, const std::vector<int>& star) {
  StarQuality q;
  for (int t : star) {
    const auto& tr = m.triangles[t];
    const Vec2 &a = m.points[tr[0]], &b = m.points[tr[1]], &c = m.points[tr[2]];
    if (orient2d(a, b, c) != Orientation::kPositive) {
      q.valid = false;
      return q;
    }
    const double angle = min_angle_deg(a, b, c);
    q.worst = std::min(q.worst, angle);
    q.deviation += 60 - angle;
    q.good += angle >= 50.0;
    const double short_of = std::max(0.0, 52.0 - angle);
    q.shortfall += short_of * short_of;
  }
  return q;
}

// The mean of v's ideal apexes over its star.
Vec2 ideal_position(const ChamberMesh& m, int v, const std::vector<int>& star) {
  Vec2 sum = Vec2::Zero();
  for (int t : star) {
    const auto& tr = m.triangles[t];
    const int k = tr[0] == v ? 0 : tr[1] == v ? 1 : 2;
    const Vec2 &a = m.points[tr[(k + 1) % 3]], &b = m.points[tr[(k + 2) % 3]];
    const Vec2 d = b - a;
    // (v, a, b) is counter-clockwise: v lies on the left of a→b.
    sum += 0.5 * (a + b) + (std::sqrt(3.0) / 2) * Vec2(-d.y(), d.x());
  }
  return sum / static_cast<double>(star.size());
}

// The nodes a sweep may skip: those it last tried without moving them,
// while no node of their star has moved since.
class QuietNodes {
 public:
  explicit QuietNodes(const ChamberMesh& m) : quiet_(m.points.size(), 0), seen_(m.points) {}
  // Wakes every node whose star holds a node that moved since the last call.
  void wake_moved(const ChamberMesh& m, const std::vector<std::vector<int>>& stars) {
    for (std::size_t v = 0; v < quiet_.size(); ++v)
      if (quiet_[v])
        for (int t : stars[v])
          for (int u : m.triangles[t])
            if (m.points[u] != seen_[u]) quiet_[v] = 0;
    seen_ = m.points;
  }
  void wake_all() { std::fill(quiet_.begin(), quiet_.end(), 0); }
  bool quiet(std::size_t v) const { return quiet_[v]; }
  void set_quiet(std::size_t v, bool q) { quiet_[v] = q; }

 private:
  std::vector<char> quiet_;
  std::vector<Vec2> seen_;  // the points at the last wake_moved
};

// One sweep of node moves. @return the number of nodes moved.
int relax_sweep(ChamberMesh& m, const std::vector<std::vector<int>>& stars, const std::vector<double>& limit,
                const std::vector<Vec2>& origin, QuietNodes& quiet) {
  quiet.wake_moved(m, stars);
  int moved = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (limit[v] <= 0 || stars[v].empty() || quiet.quiet(v)) continue;
    const StarQuality before = quality(m, stars[v]);
    const Vec2 old = m.points[v];
    Vec2 target = ideal_position(m, static_cast<int>(v), stars[v]);
    const Vec2 away = target - origin[v];
    if (away.norm() > limit[v]) target = origin[v] + (limit[v] / away.norm()) * away;
    double step = 1.0;
    bool kept = false;
    for (int trial = 0; trial < 4 && !kept; ++trial, step *= 0.5) {
      m.points[v] = old + step * (target - old);
      const StarQuality after = quality(m, stars[v]);
      kept = better(after, before);
    }
    if (!kept) m.points[v] = old;
    quiet.set_quiet(v, !kept);
    moved += kept;
  }
  return moved;
}

// The compass search's rule: no inversion, nothing new below the floor, no
// triangle lost from 50°, and either one gained or a smaller shortfall.
// The shortfall counts how far the triangles under 52° are from it, so it
// pulls the bad ones up without pushing the good ones towards 60°.
bool closer_to_50(const StarQuality& after, const StarQuality& before) {
  if (!after.valid || after.worst < std::min(before.worst, kFloorDeg) - 1e-9 || after.good < before.good)
    return false;
  return after.good > before.good || after.shortfall < before.shortfall - 1e-9;
}

// A compass search (compass_search.h, six moves per step) near the
// triangles under 50° (at the nodes of the triangles around their nodes),
// kept by closer_to_50. The ideal-apex move
// stops where the mean of a star's apexes balances (at a dislocation the
// bad triangle's apex is outvoted by the good ones); the search walks past
// that. @return the number of nodes moved.
int compass_sweep(ChamberMesh& m, const std::vector<std::vector<int>>& stars, const std::vector<double>& limit,
                  const std::vector<Vec2>& origin, QuietNodes& quiet) {
  quiet.wake_moved(m, stars);
  const std::size_t n = m.points.size();
  std::vector<char> near(n, 0);  // each angle once, not once per corner
  for (const auto& tr : m.triangles) {
    if (min_angle_deg(m.points[tr[0]], m.points[tr[1]], m.points[tr[2]]) >= 50.0) continue;
    for (int w : tr)
      for (int t : stars[w])
        for (int u : m.triangles[t]) near[u] = 1;
  }
  int moved = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (limit[v] <= 0 || stars[v].empty() || quiet.quiet(v) || !near[v]) continue;
    StarQuality best = quality(m, stars[v]);
    if (best.shortfall == 0) continue;
    double edge = 0;
    for (int t : stars[v])
      for (int u : m.triangles[t])
        if (u != static_cast<int>(v)) edge += (m.points[u] - m.points[v]).norm();
    edge /= 2.0 * stars[v].size();
    Vec2 place = m.points[v];
    const bool any = compass_search(place, edge, 6, [&](const Vec2& p) {
      if ((p - origin[v]).norm() > limit[v]) return false;
      m.points[v] = p;
      const StarQuality q = quality(m, stars[v]);
      if (!closer_to_50(q, best)) return false;
      best = q;
      return true;
    });
    m.points[v] = place;
    quiet.set_quiet(v, !any);
    moved += any;
  }
  return moved;
}

// Ideal edge count at each node: 6 inside a cluster; at a node on a free
// edge or the boundary, one more than the triangles its angle holds at 60°.
std::vector<int> ideal_valence(const ChamberMesh& m, const std::vector<std::vector<int>>& stars,
                               const std::vector<double>& limit) {
  std::vector<int> ideal(m.points.size(), 6);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (std::isinf(limit[v])) continue;  // interior node
    double angle = 0;
    for (int t : stars[v]) {
      const auto& tr = m.triangles[t];
      const int k = tr[0] == static_cast<int>(v) ? 0 : tr[1] == static_cast<int>(v) ? 1 : 2;
      const Vec2 a = m.points[tr[(k + 1) % 3]] - m.points[v], b = m.points[tr[(k + 2) % 3]] - m.points[v];
      angle += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    }
    ideal[v] = static_cast<int>(std::lround(angle / (M_PI / 3))) + 1;
  }
  return ideal;
}

// Flips interior edges of a chamber (two triangles of the same chamber on
// it; free edges and boundary segments have one, so they never flip) where
// the other diagonal is better: it brings the four nodes' edge counts closer
// to their ideal (keeping every angle >= 30°), or, at equal counts, gives a
// larger smallest angle. @return flips made.
int flip_sweep(ChamberMesh& m, const std::vector<char>& frozen, const std::vector<int>& ideal) {
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edge_tris;  // edge → (triangle, corner opposite)
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles[t][(k + 1) % 3], b = m.triangles[t][(k + 2) % 3];
      edge_tris[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(t), k});
    }
  std::vector<int> valence(m.points.size(), 0);
  for (const auto& [e, tris] : edge_tris) ++valence[e.first], ++valence[e.second];
  std::vector<char> touched(m.triangles.size(), 0);
  int flips = 0;
  for (const auto& [edge, tris] : edge_tris) {
    if (tris.size() != 2) continue;
    const auto [t0, k0] = tris[0];
    const auto [t1, k1] = tris[1];
    if (touched[t0] || touched[t1] || m.chamber_of[t0] != m.chamber_of[t1] || frozen[m.chamber_of[t0]]) continue;
    const auto T0 = m.triangles[t0], T1 = m.triangles[t1];
    const int c = T0[k0], a = T0[(k0 + 1) % 3], b = T0[(k0 + 2) % 3], d = T1[k1];
    const Vec2 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c], &pd = m.points[d];
    // Now (c, a, b) and (d, b, a); the flipped pair is (c, a, d) and (d, b, c).
    if (orient2d(pc, pa, pd) != Orientation::kPositive || orient2d(pd, pb, pc) != Orientation::kPositive) continue;
    const double before = std::min(min_angle_deg(pc, pa, pb), min_angle_deg(pd, pb, pa));
    const double after = std::min(min_angle_deg(pc, pa, pd), min_angle_deg(pd, pb, pc));
    auto dev = [&](int v, int delta) { return std::abs(valence[v] + delta - ideal[v]); };
    const int e0 = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
    const int e1 = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
    const bool flip = (e1 < e0 && after >= 30.0) || (e1 == e0 && after > before + 1e-6);
    if (!flip) continue;
    m.triangles[t0] = {c, a, d};
    m.triangles[t1] = {d, b, c};
    m.layer_of[t1] = m.layer_of[t0] = std::max(m.layer_of[t0], m.layer_of[t1]);
    --valence[a], --valence[b], ++valence[c], ++valence[d];
    touched[t0] = touched[t1] = 1;
    ++flips;
  }
  return flips;
}

}  // namespace

void relax_chambers(ChamberMesh& m, const std::vector<ChamberTemplate>& templates, const RelaxOptions& options) {
  const int rounds = std::clamp(options.passes, 0, 1000);
  const std::vector<Vec2> origin = m.points;
  std::vector<char> frozen(templates.size());
  for (std::size_t c = 0; c < templates.size(); ++c) frozen[c] = templates[c].lattice;
  const auto limit = move_limits(m, frozen, std::clamp(options.front_share, 0.0, 0.25));
  QuietNodes quiet_relax(m), quiet_compass(m);
  for (int round = 0; round < rounds; ++round) {
    const auto stars = stars_of(m);
    int moved = 0;
    for (int pass = 0; pass < 10; ++pass) {
      const int n = relax_sweep(m, stars, limit, origin, quiet_relax);
      moved += n;
      if (n == 0) break;
    }
    moved += compass_sweep(m, stars, limit, origin, quiet_compass);
    const int flips = flip_sweep(m, frozen, ideal_valence(m, stars, limit));
    if (flips > 0) quiet_relax.wake_all(), quiet_compass.wake_all();  // stars changed
    if (flips == 0 && moved == 0) break;
  }
}

}  // namespace bicameral
