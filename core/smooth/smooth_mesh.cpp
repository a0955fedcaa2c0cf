// File: smooth_mesh.cpp
// Guarded, size-weighted Laplacian smoothing (see smooth_mesh.h). The star
// of each node (its incident triangles, copied in their stored order, and
// its neighbour nodes) is stored in CSR arrays built once; each pass is a
// Gauss-Seidel sweep over the free nodes. A trial place is judged in one
// loop over the star (orientation, worst and summed quality together) that
// stops at the first triangle that already decides against it.
#include "core/smooth/smooth_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/geom/circumcenter.h"
#include "core/geom/compass_search.h"
#include "core/geom/predicates.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

// Twice the signed area of (a, b, c), and whether the triangle is
// counter-clockwise (exact: the rounded area decides when it clears the
// filter bound of orient2d(b, c, a), which is the same product difference;
// orient2d decides otherwise).
inline bool counter_clockwise(const Vec2& a, const Vec2& b, const Vec2& c, double* area2) {
  const double l = (b.x() - a.x()) * (c.y() - a.y());
  const double r = (b.y() - a.y()) * (c.x() - a.x());
  *area2 = l - r;
  if (*area2 > predicates_detail::kOrientErrBound * (std::fabs(l) + std::fabs(r))) return true;
  return orient2d(a, b, c) == Orientation::kPositive;
}

// Signed square of the sine of the smallest angle (which faces the shortest
// edge; its sine is 2A over the product of the two other edges): 3/4 at
// best, <= 0 for flat or inverted triangles. The mesher's targets are
// angles, so the smoother judges its moves by angles too; the square keeps
// the order and saves a square root.
inline double quality_of_area(double area2, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  double p;
  if (la <= lb && la <= lc) {
    p = lb * lc;
  } else if (lb <= lc) {
    p = la * lc;
  } else {
    p = la * lb;
  }
  return p > 0.0 ? area2 * std::fabs(area2) / p : 0.0;
}

inline double quality(const Vec2& a, const Vec2& b, const Vec2& c) {
  return quality_of_area(signed_area2(a, b, c), a, b, c);
}

// A node whose incident triangles all have angles of 55 degrees or more is
// left alone (sin^2 55): moving it gains nothing measurable, and skipping it
// saves about a quarter of the time.
constexpr double kGoodEnough = 0.8191520442889918 * 0.8191520442889918;

// A move that lowers the star's worst triangle is still kept if that stays
// at 45 degrees or more (sin^2 45) and the star as a whole gets better (its
// sum of sines of smallest angles): the worst-only rule stops wherever two
// triangles trade their angles, and graded meshes are full of such stars.
constexpr double kFloor = 0.5;

// sin² 50°: the compass search works at nodes with a triangle below it.
constexpr double kSin50Sq = 0.766044443118978 * 0.766044443118978;
// How far the compass search may take a node, in its star's mean edges,
// and how much longer it may make the longest edge at the node.
constexpr double kCompassReach = 0.25;
constexpr double kCompassGrowth = 1.03;

struct Stars {
  std::vector<int> tri_start;              // CSR: incident triangles of each node
  std::vector<std::array<int, 3>> tris;    // ... copied, in their stored order
  std::vector<int> nbr_start, nbrs;        // CSR: neighbour nodes of each node
};

// Nodes (or triangles) handled between two cancel polls.
constexpr std::size_t kPollEvery = 8192;

absl::Status poll(const CancelToken* cancel, std::size_t i) {
  return (cancel != nullptr && i % kPollEvery == kPollEvery - 1) ? cancel->check() : absl::OkStatus();
}

absl::Status build_stars(const TriMesh2& mesh, const CancelToken* cancel, Stars* out) {
  const int n = static_cast<int>(mesh.points.size());
  Stars& s = *out;
  s.tri_start.assign(n + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) ++s.tri_start[v + 1];
  for (int v = 0; v < n; ++v) s.tri_start[v + 1] += s.tri_start[v];
  s.tris.resize(s.tri_start[n]);
  std::vector<int> fill(s.tri_start.begin(), s.tri_start.end() - 1);
  for (const auto& t : mesh.triangles)
    for (int v : t) s.tris[fill[v]++] = t;
  // Neighbours: the other vertices of the incident triangles, deduplicated
  // with a per-node marker (no sorting).
  s.nbr_start.assign(n + 1, 0);
  s.nbrs.clear();
  s.nbrs.reserve(s.tris.size());
  std::vector<int> seen(n, -1);
  for (int v = 0; v < n; ++v) {
    absl::Status st = poll(cancel, static_cast<std::size_t>(v));
    if (!st.ok()) return st;
    for (int k = s.tri_start[v]; k < s.tri_start[v + 1]; ++k) {
      for (int w : s.tris[k]) {
        if (w == v || seen[w] == v) continue;
        seen[w] = v;
        s.nbrs.push_back(w);
      }
    }
    s.nbr_start[v + 1] = static_cast<int>(s.nbrs.size());
  }
  return absl::OkStatus();
}

// Measures of a node's star, read from the mesh as it stands.
class StarMeasures {
 public:
  StarMeasures(const TriMesh2& mesh, const Stars& stars) : points_(mesh.points), stars_(stars) {}

  // Smallest quality (signed sin² of the smallest angle) over v's
  // triangles, and the sum over the star of the sine of each one's.
  void worst_and_sum(int v, double* worst, double* sum) const {
    double q = INFINITY, s = 0;
    for (int k = stars_.tri_start[v]; k < stars_.tri_start[v + 1]; ++k) {
      const double x = of(stars_.tris[k]);
      q = std::min(q, x);
      s += std::sqrt(std::max(0.0, x));
    }
    *worst = q, *sum = s;
  }
  // The same at v's place as it stands, false (and no figures) if a
  // triangle is not counter-clockwise (exact) or one's quality is under
  // `reject_below`, so that the place fails whatever the rest.
  bool valid_worst_and_sum(int v, double reject_below, double* worst, double* sum) const {
    double q = INFINITY, s = 0;
    for (int k = stars_.tri_start[v]; k < stars_.tri_start[v + 1]; ++k) {
      const auto& t = stars_.tris[k];
      const Vec2 &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]];
      double area2;
      if (!counter_clockwise(a, b, c, &area2)) return false;
      const double x = quality_of_area(area2, a, b, c);
      if (x < reject_below) return false;
      q = std::min(q, x);
      s += std::sqrt(std::max(0.0, x));
    }
    *worst = q, *sum = s;
    return true;
  }
  // Every triangle of v's star counter-clockwise (exact).
  bool valid(int v) const {
    double area2;
    for (int k = stars_.tri_start[v]; k < stars_.tri_start[v + 1]; ++k) {
      const auto& t = stars_.tris[k];
      if (!counter_clockwise(points_[t[0]], points_[t[1]], points_[t[2]], &area2)) return false;
    }
    return true;
  }

  struct Score {
    double worst = INFINITY;  // smallest sin² of a smallest angle
    int good = 0;             // triangles at 50° or more
    double sum = 0;           // sum of the sines of the smallest angles
    double longest = 0;       // squared length of the star's longest edge at v
  };
  // The score of v's star; false (score unfinished) as soon as its worst
  // falls under `worst_below` or its longest edge passes `longest_above`.
  bool score(int v, double worst_below, double longest_above, Score* out) const {
    Score s;
    for (int k = stars_.tri_start[v]; k < stars_.tri_start[v + 1]; ++k) {
      const auto& t = stars_.tris[k];
      const double q = of(t);
      s.worst = std::min(s.worst, q);
      s.good += q >= kSin50Sq;
      s.sum += std::sqrt(std::max(0.0, q));
      for (int w : t)
        if (w != v) s.longest = std::max(s.longest, (points_[w] - points_[v]).squaredNorm());
      if (s.worst < worst_below || s.longest > longest_above) return false;
    }
    *out = s;
    return true;
  }

 private:
  double of(const std::array<int, 3>& t) const { return quality(points_[t[0]], points_[t[1]], points_[t[2]]); }

  const std::vector<Vec2>& points_;
  const Stars& stars_;
};

class Smoother {
 public:
  Smoother(TriMesh2& mesh, const Stars& stars, const SizeField2& size, bool optimal_delaunay,
           const std::vector<double>* known_sizes)
      : mesh_(mesh), stars_(stars), star_(mesh, stars), size_(size), optimal_delaunay_(optimal_delaunay),
        h_(known_sizes != nullptr ? *known_sizes : std::vector<double>(mesh.points.size(), 0.0)) {}

  // The first size field value found invalid, as an error; OK if none.
  const absl::Status& status() const { return status_; }
  // The sizes asked so far (0 = not asked), at the nodes' places on entry.
  std::vector<double>& sizes() { return h_; }

  // One attempt to move node v; true if it moved.
  bool relax(int v) {
    const int nb0 = stars_.nbr_start[v], nb1 = stars_.nbr_start[v + 1];
    if (nb1 - nb0 < 2) return false;
    double before, before_sum;
    star_.worst_and_sum(v, &before, &before_sum);
    if (before >= kGoodEnough) return false;
    Vec2 target(0, 0);
    double wsum = 0.0;
    for (int k = nb0; k < nb1; ++k) {
      const int w = stars_.nbrs[k];
      const double weight = 2.0 / (h(v) + h(w));  // 1 / h at the edge
      target += weight * mesh_.points[w];
      wsum += weight;
    }
    target /= wsum;
    if (!status_.ok()) return false;
    const Vec2 old = mesh_.points[v];
    // Three places to go: the weighted centroid, and halfway from it to the
    // mean apex of equilateral triangles over the star's opposite edges, or
    // to the star's optimal-Delaunay place (the apexes or that place alone
    // round triangles faster but let the worst ones and the neighbour size
    // ratio slip). The move that passes and makes the star best is kept.
    Vec2 places[3] = {target, 0.5 * (target + ideal_apex(v))};
    int place_count = 2;
    if (optimal_delaunay_) places[place_count++] = 0.5 * (target + odt_point(v));
    // A trial passes if its worst beats `before`, or stays at or above
    // min(before, kFloor) while the star's sum grows: under that it fails.
    const double reject_below = std::min(before, kFloor);
    Vec2 best = old;
    double best_sum = 0;
    bool moved = false;
    for (int p = 0; p < place_count; ++p) {
      const Vec2& place = places[p];
      // Full step, then shorter ones (the star may not be convex).
      double step = 1.0;
      for (int trial = 0; trial < 4; ++trial, step *= 0.5) {
        mesh_.points[v] = old + step * (place - old);
        double w, s;
        if (!star_.valid_worst_and_sum(v, reject_below, &w, &s)) continue;
        if (w > before || s > before_sum + 1e-6) {
          if (!moved || s > best_sum) best = mesh_.points[v], best_sum = s, moved = true;
          break;
        }
      }
    }
    mesh_.points[v] = moved ? best : old;
    return moved;
  }

 private:
  // Target size at node v, asked once, where the node was before it first
  // moved (a node's own move always asks first): only the nodes the sweeps
  // reach pay for a look-up.
  double h(int v) {
    if (h_[v] > 0.0) return h_[v];
    const double value = size_.size_at(mesh_.points[v]);
    if (!(value > 0.0) || !std::isfinite(value)) {
      if (status_.ok())
        status_ = absl::InvalidArgumentError(absl::StrCat("smooth_mesh: the size field returned ", value, " at node ", v));
      return 1.0;
    }
    return h_[v] = value;
  }

  // The optimal Delaunay triangulation place of v (Chen and Xu): the mean
  // of the circumcentres of its triangles weighted by area / h (h at the
  // triangle's nodes). Weights by area alone flatten a size gradation;
  // area / h² lost the neighbour size ratio on the plate cases.
  Vec2 odt_point(int v) {
    Vec2 sum(0, 0);
    double wsum = 0;
    const int t0 = stars_.tri_start[v], t1 = stars_.tri_start[v + 1];
    for (int k = t0; k < t1; ++k) {
      const auto& t = stars_.tris[k];
      const Vec2& a = mesh_.points[t[0]];
      const Vec2& b = mesh_.points[t[1]];
      const Vec2& c = mesh_.points[t[2]];
      Vec2 cc;
      const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      if (!(area > 0) || !circumcenter(a, b, c, &cc)) return mesh_.points[v];
      const double hh = (h(t[0]) + h(t[1]) + h(t[2])) / 3;
      const double w = area / hh;
      sum += w * cc;
      wsum += w;
    }
    return wsum > 0 ? Vec2(sum / wsum) : mesh_.points[v];
  }

  // The mean over v's triangles of the apex, on v's side, of the
  // equilateral triangle over the edge opposite v.
  Vec2 ideal_apex(int v) const {
    Vec2 sum(0, 0);
    const int t0 = stars_.tri_start[v], t1 = stars_.tri_start[v + 1];
    for (int k = t0; k < t1; ++k) {
      const auto& t = stars_.tris[k];
      const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      const Vec2& a = mesh_.points[t[(i + 1) % 3]];
      const Vec2& b = mesh_.points[t[(i + 2) % 3]];
      const Vec2 d = b - a;
      sum += 0.5 * (a + b) + (std::sqrt(3.0) / 2) * Vec2(-d.y(), d.x());
    }
    return sum / std::max(1, t1 - t0);
  }

  TriMesh2& mesh_;
  const Stars& stars_;
  const StarMeasures star_;
  const SizeField2& size_;
  const bool optimal_delaunay_;
  std::vector<double> h_;  // 0 = not asked yet
  absl::Status status_;
};

absl::Status check_arguments(const char* who, const TriMesh2& mesh, const std::vector<bool>& fixed, int passes) {
  const std::size_t n = mesh.points.size();
  if (fixed.size() != n)
    return absl::InvalidArgumentError(absl::StrCat(who, ": fixed has ", fixed.size(), " flags for ", n, " points"));
  if (passes < 0 || passes > 100)
    return absl::InvalidArgumentError(absl::StrCat(who, ": passes = ", passes, " (0 .. 100 allowed)"));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int v : mesh.triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= n)
        return absl::InvalidArgumentError(absl::StrCat(who, ": triangle ", t, " has node ", v, " out of range"));
  return absl::OkStatus();
}

// The compass search of polish_bad_triangles (compass_search.h, three
// moves per step) at node v if its star holds a triangle under 50°, no
// farther than kCompassReach of the star's mean edge from `origin`. A move
// is kept if the star stays valid, no triangle leaves 50°, the worst stays
// at kFloor or above (or where it was), the longest edge at v grows by at
// most kCompassGrowth, and a triangle reaches 50° or the star's sum of
// sines of smallest angles grows (the mean angle, not just the worst).
// The edge bound keeps the moves from enlarging elements, which on a curved
// face would raise the chordal error.
bool polish_node(TriMesh2& mesh, const Stars& stars, const StarMeasures& star, int v, const Vec2& origin) {
  const int nb0 = stars.nbr_start[v], nb1 = stars.nbr_start[v + 1];
  if (nb1 - nb0 < 2) return false;
  StarMeasures::Score start;
  star.score(v, -INFINITY, INFINITY, &start);
  if (start.worst >= kSin50Sq) return false;
  double edge = 0;
  for (int k = nb0; k < nb1; ++k) edge += (mesh.points[stars.nbrs[k]] - mesh.points[v]).norm();
  edge /= nb1 - nb0;
  StarMeasures::Score best = start;
  Vec2 place = mesh.points[v];
  const double longest_above = kCompassGrowth * kCompassGrowth * start.longest;
  const bool moved = compass_search(place, edge, 3, [&](const Vec2& p) {
    if ((p - origin).norm() > kCompassReach * edge) return false;
    mesh.points[v] = p;
    StarMeasures::Score q;
    if (!star.score(v, std::min(best.worst, kFloor), longest_above, &q)) return false;
    if (q.good < best.good || q.sum < best.sum - 1e-12) return false;
    if (q.good == best.good && q.sum <= best.sum + 1e-9) return false;
    if (!star.valid(v)) return false;  // the exact test only for a move that would be kept
    best = q;
    return true;
  });
  mesh.points[v] = place;
  return moved;
}

}  // namespace

absl::Status smooth_mesh(TriMesh2& mesh, const std::vector<bool>& fixed, const SizeField2& size, int passes,
                         const CancelToken* cancel, bool optimal_delaunay, std::vector<double>* sizes) {
  BICAMERAL_RETURN_IF_ERROR(check_arguments("smooth_mesh", mesh, fixed, passes));
  const std::size_t n = mesh.points.size();
  if (sizes != nullptr && sizes->size() != n)
    return absl::InvalidArgumentError(absl::StrCat("smooth_mesh: ", sizes->size(), " sizes for ", n, " points"));
  if (passes == 0) return absl::OkStatus();
  Stars stars;
  BICAMERAL_RETURN_IF_ERROR(build_stars(mesh, cancel, &stars));
  Smoother smoother(mesh, stars, size, optimal_delaunay, sizes);
  // Progress (cancel.h): the whole call counts as one point per node, a
  // share after each pass and the rest at the end.
  std::size_t counted = 0;
  // A node is tried again only once its star changed since its last try
  // (it or a neighbour moved): a try at an unchanged star asks no new size
  // and fails as it did, so the result is the full sweeps' to the bit.
  std::vector<char> changed(n, 1);
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t moved = 0;
    for (std::size_t v = 0; v < n; ++v) {
      BICAMERAL_RETURN_IF_ERROR(poll(cancel, v));
      if (fixed[v] || !changed[v]) continue;
      changed[v] = 0;
      if (smoother.relax(static_cast<int>(v))) {
        ++moved;
        changed[v] = 1;
        for (int k = stars.nbr_start[v]; k < stars.nbr_start[v + 1]; ++k) changed[stars.nbrs[k]] = 1;
      }
      BICAMERAL_RETURN_IF_ERROR(smoother.status());
    }
    if (cancel != nullptr) cancel->add_progress(n / passes);
    counted += n / passes;
    if (moved == 0) break;
  }
  if (cancel != nullptr) cancel->add_progress(n - counted);
  if (sizes != nullptr) sizes->swap(smoother.sizes());
  return absl::OkStatus();
}

absl::Status polish_bad_triangles(TriMesh2& mesh, const std::vector<bool>& fixed, int passes,
                                  const CancelToken* cancel) {
  BICAMERAL_RETURN_IF_ERROR(check_arguments("polish_bad_triangles", mesh, fixed, passes));
  const std::size_t n = mesh.points.size();
  if (passes == 0) return absl::OkStatus();
  Stars stars;
  BICAMERAL_RETURN_IF_ERROR(build_stars(mesh, cancel, &stars));
  const StarMeasures star(mesh, stars);
  const std::vector<Vec2> origin = mesh.points;
  // A pass after the first revisits only the nodes whose star moved: the
  // search at any other node would find what it found before.
  std::vector<char> active(n, 1), next(n, 0);
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t moved = 0;
    std::fill(next.begin(), next.end(), 0);
    for (std::size_t v = 0; v < n; ++v) {
      BICAMERAL_RETURN_IF_ERROR(poll(cancel, v));
      if (fixed[v] || !active[v] || !polish_node(mesh, stars, star, static_cast<int>(v), origin[v])) continue;
      ++moved;
      next[v] = 1;
      for (int k = stars.nbr_start[v]; k < stars.nbr_start[v + 1]; ++k) next[stars.nbrs[k]] = 1;
    }
    if (moved == 0) break;
    active.swap(next);
  }
  return absl::OkStatus();
}

}  // namespace bicameral
