// File: row_patterns.cpp
// The rows pattern of template_patterns.h: fronts with their own node
// spacing (layer functions, a linear g(r), corners no lattice fits), zipped
// front to front. Each front's node count (and, for the closed fronts of an
// interior chamber, its phase) is picked among a few candidates by the
// quality of the strip it makes with the front before: the share of
// triangles whose smallest angle is at least 50°, then the worst angle.
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/chamber/cluster_state.h"
#include "core/chamber/template_patterns.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

struct Strip {
  std::vector<std::array<int, 3>> triangles;  // indices: lower chain first, then upper
  double score = -1;                          // < 0: the zipper could not close the strip
};

double score_of(const std::vector<Vec2>& pts, const std::vector<std::array<int, 3>>& tris) {
  if (tris.empty()) return -1;
  int good = 0;
  double worst = 180;
  for (const auto& t : tris) {
    const double a = min_angle_deg(pts[t[0]], pts[t[1]], pts[t[2]]);
    good += a >= 50.0;
    worst = std::min(worst, a);
  }
  // A triangle under the advance's floor (kMinChamberAngleDeg) would be
  // dropped and leave a hole in the chamber: such strips rank last.
  const double score = static_cast<double>(good) / tris.size() + 1e-4 * worst;
  return worst < kMinChamberAngleDeg ? 0.25 * score : score;
}

// Position of each chain node along its chain in [0, 1]: the angle around
// the source (closed chains, from `origin`) or the arc length share (open).
std::vector<double> chain_positions(const std::vector<Vec2>& pts, int first, int count, bool closed, const Vec2& S,
                                    const Vec2& origin) {
  std::vector<double> pos(count, 0.0);
  if (closed) {
    const double a0 = std::atan2(origin.y() - S.y(), origin.x() - S.x());
    for (int i = 0; i < count; ++i) {
      const Vec2 d = pts[first + i] - S;
      double a = std::atan2(d.y(), d.x()) - a0;
      while (a < 0) a += 2 * M_PI;
      while (a >= 2 * M_PI) a -= 2 * M_PI;
      pos[i] = a / (2 * M_PI);
    }
    return pos;
  }
  for (int i = 1; i < count; ++i) pos[i] = pos[i - 1] + (pts[first + i] - pts[first + i - 1]).norm();
  for (double& x : pos) x = pos.back() > 0 ? x / pos.back() : 0;
  return pos;
}

// Zips the chains lower (p nodes) and upper (q nodes), both running
// counter-clockwise around the source, into triangles: each step takes
// (l_i, u_j, u_j+1) or (l_i, u_j, l_i+1), the one whose new node comes first
// along the chains (a merge by position, valid for nested fronts); where the
// two come within a quarter spacing of each other the better triangle wins.
// Closed chains wrap; an open chain's ends meet the other chain's ends.
Strip zip(const std::vector<Vec2>& pts, int p, int q, bool closed, int upper_start, const Vec2& S) {
  Strip out;
  // A lower "chain" of one node is the source: the strip is a fan around it.
  const int steps_lower = p == 1 ? 0 : (closed ? p : p - 1), steps_upper = closed ? q : q - 1;
  auto L = [&](int a) { return a % p; };
  auto U = [&](int b) { return p + (upper_start + b) % q; };
  const std::vector<double> lp = chain_positions(pts, 0, p, closed, S, pts[0]);
  std::vector<double> up(q + 1);
  for (int b = 0; b <= q; ++b) {
    const Vec2 d = pts[U(b)] - S, d0 = pts[0] - S;
    double a = closed ? std::atan2(d.y(), d.x()) - std::atan2(d0.y(), d0.x()) : 0;
    while (closed && a < -M_PI) a += 2 * M_PI;
    while (closed && a >= M_PI) a -= 2 * M_PI;
    up[b] = closed ? a / (2 * M_PI) + b / 1e9 : 0;
  }
  if (closed) {
    for (int b = 1; b <= q; ++b) while (up[b] <= up[b - 1]) up[b] += 1;  // unwrap, increasing
  } else {
    const auto pos = chain_positions(pts, p, q, false, S, pts[0]);
    for (int b = 0; b < q; ++b) up[b] = pos[b];
  }
  auto lower_pos = [&](int a) { return a >= p ? 1.0 + lp[a - p] : lp[a]; };
  const double tie = 0.25 / std::max(p, q);
  int i = 0, j = 0;
  for (int step = 0; step < steps_lower + steps_upper; ++step) {
    const bool can_up = j < steps_upper, can_low = i < steps_lower;
    const std::array<int, 3> upt{L(i), U(j), U(j + 1)}, lowt{L(i), U(j), L(i + 1)};
    const bool up_ok = can_up && orient2d(pts[upt[0]], pts[upt[1]], pts[upt[2]]) == Orientation::kPositive;
    const bool low_ok = can_low && orient2d(pts[lowt[0]], pts[lowt[1]], pts[lowt[2]]) == Orientation::kPositive;
    if (!up_ok && !low_ok) return out;  // score stays < 0
    bool take_up = up_ok;
    if (up_ok && low_ok) {
      const double du = up[j + 1], dl = lower_pos(i + 1);
      take_up = du < dl;
      if (std::abs(du - dl) < tie)
        take_up = min_angle_deg(pts[upt[0]], pts[upt[1]], pts[upt[2]]) >=
                  min_angle_deg(pts[lowt[0]], pts[lowt[1]], pts[lowt[2]]);
    }
    out.triangles.push_back(take_up ? upt : lowt);
    take_up ? ++j : ++i;
  }
  out.score = score_of(pts, out.triangles);
  return out;
}

// The zip of lower (its points) and front, the front starting at its node
// nearest in angle to lower's first.
Strip zip_fronts(const std::vector<Vec2>& lower, const std::vector<Vec2>& front, const Vec2& S) {
  std::vector<Vec2> pts = lower;
  pts.insert(pts.end(), front.begin(), front.end());
  const int p = static_cast<int>(lower.size()), q = static_cast<int>(front.size());
  int upper_start = 0;
  if (p > 1) {
    const Vec2 d0 = lower[0] - S;
    double best_cos = -2;
    for (int j = 0; j < q; ++j) {
      const Vec2 dj = front[j] - S;
      const double cs = d0.dot(dj) / std::max(1e-300, d0.norm() * dj.norm());
      if (cs > best_cos) best_cos = cs, upper_start = j;
    }
  }
  return zip(pts, p, q, true, upper_start, S);
}

// Points of an open front: n segments spread by arc length over the ray polygon.
std::vector<Vec2> open_front(const ChamberRays& rays, int k, int n) {
  std::vector<Vec2> poly;
  for (int r = 0; r <= rays.sectors(); ++r) poly.push_back(rays.point(r, k));
  std::vector<double> acc{0};
  for (std::size_t i = 1; i < poly.size(); ++i) acc.push_back(acc.back() + (poly[i] - poly[i - 1]).norm());
  std::vector<Vec2> out{poly.front()};
  std::size_t seg = 1;
  for (int j = 1; j < n; ++j) {
    const double s = acc.back() * j / n;
    while (seg + 1 < acc.size() && acc[seg] < s) ++seg;
    const double len = acc[seg] - acc[seg - 1];
    const double u = len > 0 ? (s - acc[seg - 1]) / len : 0;
    out.push_back((1 - u) * poly[seg - 1] + u * poly[seg]);
  }
  out.push_back(poly.back());
  return out;
}

// Points of a closed (circular) front of n nodes, rotated by `phase` spacings.
std::vector<Vec2> closed_front(const ChamberRays& rays, int k, int n, double phase) {
  const Vec2 d = rays.point(0, k) - rays.source();
  const double radius = d.norm(), theta0 = std::atan2(d.y(), d.x());
  std::vector<Vec2> out;
  for (int j = 0; j < n; ++j) {
    const double t = theta0 + 2 * M_PI * (j + phase) / n;
    out.push_back(rays.source() + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return out;
}

struct Candidate {
  std::vector<Vec2> front;
  Strip strip;
};

// The best next front over the candidate counts (and phases when closed).
Candidate best_front(const ChamberRays& rays, int k, double size, const std::vector<Vec2>& lower) {
  const bool closed = rays.closed();
  const Vec2 S = rays.source();
  double length = 0;
  if (closed) {
    length = 2 * M_PI * (rays.point(0, k) - S).norm();
  } else {
    for (int r = 0; r < rays.sectors(); ++r) length += (rays.point(r + 1, k) - rays.point(r, k)).norm();
  }
  const int floor_n = closed ? 6 : 1;
  const int n0 = std::max(floor_n, static_cast<int>(std::lround(length / size)));
  Candidate best;
  const bool first = closed && k == 1;  // six equilateral triangles around the source
  for (int n = std::max(floor_n, n0 - 1); n <= n0 + 1; ++n) {
    for (int ph = 0; ph < (closed && !first ? 4 : 1); ++ph) {
      Candidate c;
      c.front = closed ? closed_front(rays, k, first ? 6 : n, 0.25 * ph) : open_front(rays, k, n);
      if (closed) {
        c.strip = zip_fronts(lower, c.front, S);
      } else {
        std::vector<Vec2> pts = lower;
        pts.insert(pts.end(), c.front.begin(), c.front.end());
        c.strip = zip(pts, static_cast<int>(lower.size()), static_cast<int>(c.front.size()), false, 0, S);
      }
      if (c.strip.score > best.strip.score) best = std::move(c);
      if (first) break;
    }
    if (first) break;
  }
  return best;
}

}  // namespace

absl::StatusOr<ChamberTemplate> rows_pattern(const ChamberRays& rays, const std::vector<double>& sizes, int fronts) {
  ChamberTemplate out;
  TemplateNode center;
  center.point = rays.source();
  center.domain_point = rays.center_point();
  out.nodes.push_back(center);
  out.center = 0;
  std::vector<int> lower_ids{0};
  const int m = rays.sectors();
  for (int k = 1; k <= fronts; ++k) {
    std::vector<Vec2> lower;
    for (int id : lower_ids) lower.push_back(out.nodes[id].point);
    const double size = sizes[std::min<std::size_t>(k - 1, sizes.size() - 1)];
    Candidate c = best_front(rays, k, size, lower);
    if (c.strip.score < 0) break;  // the fronts cannot be zipped further: the template ends here
    std::vector<int> upper_ids;
    for (std::size_t j = 0; j < c.front.size(); ++j) {
      const bool end = !rays.closed() && (j == 0 || j + 1 == c.front.size());
      if (end) {
        upper_ids.push_back(add_ray_node(rays, j == 0 ? 0 : m, k, out));
      } else {
        TemplateNode n;
        n.point = c.front[j];
        out.nodes.push_back(n);
        upper_ids.push_back(static_cast<int>(out.nodes.size()) - 1);
      }
    }
    const int p = static_cast<int>(lower_ids.size());
    for (const auto& t : c.strip.triangles) {
      TemplateTriangle tt;
      for (int v = 0; v < 3; ++v) tt.nodes[v] = t[v] < p ? lower_ids[t[v]] : upper_ids[t[v] - p];
      tt.layer = k;
      out.triangles.push_back(tt);
    }
    if (out.triangles.size() > kMaxTemplateTriangles)
      return absl::ResourceExhaustedError(
          absl::StrFormat("a chamber template would have more than %d triangles", kMaxTemplateTriangles));
    lower_ids = std::move(upper_ids);
    out.layers = k;
  }
  return out;
}

namespace {

// Appends the nodes of `front` and the strip that zips it to `lower`;
// @return the new front's node ids.
std::vector<int> add_strip(ChamberTemplate& out, const std::vector<int>& lower, const std::vector<Vec2>& front,
                           const Strip& strip, int layer) {
  std::vector<int> upper;
  for (const Vec2& p : front) {
    TemplateNode n;
    n.point = p;
    out.nodes.push_back(n);
    upper.push_back(static_cast<int>(out.nodes.size()) - 1);
  }
  const int p = static_cast<int>(lower.size());
  for (const auto& t : strip.triangles) {
    TemplateTriangle tt;
    for (int v = 0; v < 3; ++v) tt.nodes[v] = t[v] < p ? lower[t[v]] : upper[t[v] - p];
    tt.layer = layer;
    out.triangles.push_back(tt);
  }
  return upper;
}

}  // namespace

absl::StatusOr<ChamberTemplate> polar_rows_pattern(const LocalChamber& chamber, const ChamberLayers& layers,
                                                   const PolarRowsPlan& plan) {
  const std::size_t budget = 6 * static_cast<std::size_t>(plan.core_rings) * plan.core_rings +
                             2 * static_cast<std::size_t>(plan.nodes) * plan.rows.size();
  if (budget > kMaxTemplateTriangles)
    return absl::ResourceExhaustedError(
        absl::StrFormat("a chamber template would have more than %d triangles", kMaxTemplateTriangles));
  const Vec2 S = chamber.source;
  const double theta0 = std::atan2(chamber.direction.y(), chamber.direction.x());
  ChamberTemplate out;
  TemplateNode center;
  center.point = S;
  out.nodes.push_back(center);
  out.center = 0;
  std::vector<int> lower_ids{0};
  std::vector<Vec2> lower{S};
  auto append = [&](const std::vector<Vec2>& front, const Strip& strip, int layer) {
    lower_ids = add_strip(out, lower_ids, front, strip, layer);
    lower = front;
  };
  // Layer 1: the hexagonal lattice, ring k with 6k nodes on the hexagon of
  // radius k·a (every triangle equilateral).
  const double a = layers.radii[0] / plan.core_rings;
  for (int k = 1; k <= plan.core_rings; ++k) {
    std::vector<Vec2> ring;
    for (int side = 0; side < 6; ++side) {
      const double t0 = theta0 + side * M_PI / 3, t1 = t0 + M_PI / 3;
      const Vec2 c0 = S + k * a * Vec2(std::cos(t0), std::sin(t0)), c1 = S + k * a * Vec2(std::cos(t1), std::sin(t1));
      for (int i = 0; i < k; ++i) ring.push_back(c0 + (static_cast<double>(i) / k) * (c1 - c0));
    }
    const Strip strip = zip_fronts(lower, ring, S);
    if (strip.score < 0) return absl::InternalError("polar rows: the hexagonal core did not zip");
    append(ring, strip, 1);
  }
  // Rows: circles of n nodes, each at the phase whose strip scores best;
  // then the transition rows', spaced 1.2 times their thickness.
  std::vector<double> rows = plan.rows;
  std::vector<int> counts(rows.size(), plan.nodes), layer_of = plan.layer;
  const double rim = rows.empty() ? layers.radii.back() : rows.back();
  for (double r : chamber.transition_radii) {
    const double at = rim + (r - chamber.radius), previous = rows.empty() ? rim : rows.back();
    rows.push_back(at);
    counts.push_back(std::max(plan.nodes, static_cast<int>(std::lround(2 * M_PI * at / (1.2 * (at - previous))))));
    layer_of.push_back(layer_of.empty() ? 2 : layer_of.back() + 1);
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<Vec2> best_front;
    Strip best;
    for (int ph = 0; ph < 8; ++ph) {
      std::vector<Vec2> front;
      for (int j = 0; j < counts[i]; ++j) {
        const double t = theta0 + 2 * M_PI * (j + ph / 8.0) / counts[i];
        front.push_back(S + rows[i] * Vec2(std::cos(t), std::sin(t)));
      }
      Strip strip = zip_fronts(lower, front, S);
      if (strip.score > best.score) best = std::move(strip), best_front = std::move(front);
    }
    if (best.score < 0) break;  // cannot zip further: the template ends here
    append(best_front, best, layer_of[i]);
  }
  out.layers = out.triangles.empty() ? 0 : out.triangles.back().layer;
  return out;
}

}  // namespace bicameral
