// File: measure_quality.cpp
// One pass over the elements (shape, orientation, size), one pass over the
// unique edges (conformity, neighbour sizes, seams). Edges are deduplicated
// by a counting sort on their smaller node, so the cost is linear in the
// mesh and no associative container sits in the hot loop.
#include "core/quality/measure_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <iterator>
#include <numeric>
#include <utility>
#include <vector>

#include "core/quality/quad_metrics.h"
#include "core/quality/triangle_metrics.h"

namespace bicameral {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Fills a summary from the per-element values (all finite, and positive on a
// log-scale sketch, as the element metrics guarantee).
void summarise(const std::vector<double>& values, MetricSummary& s) {
  s.count = values.size();
  if (values.empty()) return;
  double lo = values[0], hi = values[0], sum = 0.0;
  for (double v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  s.min = lo;
  s.max = hi;
  s.mean = sum / static_cast<double>(values.size());
  const std::vector<double> p = s.sketch.add_all_exact(values, {0.01, 0.99});
  s.p1 = p[0];
  s.p99 = p[1];
}

struct Samples {
  std::vector<double> tri_min_angle, tri_max_angle, tri_gamma, tri_aspect;
  std::vector<double> quad_sj, quad_min_angle, quad_max_angle, quad_skew, quad_warp;
};

// What the edge pass needs to know about each element.
struct ElementInfo {
  std::vector<double> size;  // √area, NaN when degenerate or invalid
  std::vector<char> valid;   // every node index in range
};

void record_triangle(const TriangleMetrics& m, QualityStats& stats, Samples& s) {
  s.tri_min_angle.push_back(m.min_angle_deg);
  s.tri_max_angle.push_back(m.max_angle_deg);
  s.tri_gamma.push_back(m.gamma);
  s.tri_aspect.push_back(m.aspect_ratio);
  stats.triangle.min_angle_histogram.add(m.min_angle_deg);
  stats.triangle.gamma_histogram.add(m.gamma);
}

void record_quad(const QuadMetrics& m, QualityStats& stats, Samples& s) {
  s.quad_sj.push_back(m.scaled_jacobian);
  s.quad_min_angle.push_back(m.min_angle_deg);
  s.quad_max_angle.push_back(m.max_angle_deg);
  s.quad_skew.push_back(m.skew_deg);
  s.quad_warp.push_back(m.warp_deg);
  stats.quad.scaled_jacobian_histogram.add(m.scaled_jacobian);
}

// Elements and edges are measured in blocks of kMeasureBlock, kMeasureBatch
// blocks at a time (run_in_order): their figures are computed on the
// runner's threads and recorded in order, so every figure is the one a
// single pass gives.
constexpr std::size_t kMeasureBlock = 1 << 12;
constexpr std::size_t kMeasureBatch = 16;

// True once the token fired (checked between batches).
std::function<bool()> stopping(const CancelToken* cancel) {
  return [cancel] { return cancel != nullptr && !cancel->check().ok(); };
}

template <class Metrics, class Compute, class Record>
void measure_in_blocks(const FaceMesh& mesh, const ParallelRunner& parallel, const CancelToken* cancel,
                       QualityStats& stats, ElementInfo& info, Compute&& compute, Record&& record) {
  const int k = mesh.nodes_per_element();
  const std::size_t ne = info.valid.size();
  const auto nn = static_cast<long long>(mesh.nodes.size());
  std::vector<std::vector<Metrics>> metrics(kMeasureBatch);
  run_in_order(
      parallel, ne, kMeasureBlock, kMeasureBatch,
      [&](std::size_t slot, std::size_t lo, std::size_t hi) {
        metrics[slot].resize(hi - lo);
        for (std::size_t e = lo; e < hi; ++e) {
          const int* v = &mesh.elements[e * static_cast<std::size_t>(k)];
          bool valid = true;
          for (int j = 0; j < k; ++j) valid = valid && v[j] >= 0 && v[j] < nn;
          info.valid[e] = valid ? 1 : 0;
          if (!valid) continue;
          std::array<Vec3, 4> p;
          Vec3 centroid = Vec3::Zero();
          for (int j = 0; j < k; ++j) centroid += (p[j] = mesh.nodes[static_cast<std::size_t>(v[j])]);
          metrics[slot][e - lo] = compute(p, centroid / k);
        }
      },
      [&](std::size_t slot, std::size_t lo, std::size_t hi) {
        for (std::size_t e = lo; e < hi; ++e) {
          const Metrics& m = metrics[slot][e - lo];
          if (!info.valid[e] || m.degenerate) {
            ++stats.degenerate;
            continue;
          }
          record(m);
          if (m.inverted) ++stats.inverted;
          info.size[e] = std::sqrt(m.area);
        }
      },
      stopping(cancel));
}

ElementInfo measure_elements(const FaceMesh& mesh, const std::function<Vec3(const Vec3&)>& normal_at,
                             QualityStats& stats, const CancelToken* cancel, const ParallelRunner& parallel) {
  const int k = mesh.nodes_per_element();
  const std::size_t ne = mesh.elements.size() / static_cast<std::size_t>(k);
  const bool quad = mesh.element_type == ElementType::kQuad;
  ElementInfo info{std::vector<double>(ne, kNaN), std::vector<char>(ne, 0)};
  Samples s;
  // Reserved up front: growing four to five 8 MB vectors by doubling costs
  // more than the metrics themselves on a 10^6-element face.
  if (quad) {
    for (auto* v : {&s.quad_sj, &s.quad_min_angle, &s.quad_max_angle, &s.quad_skew, &s.quad_warp}) v->reserve(ne);
  } else {
    for (auto* v : {&s.tri_min_angle, &s.tri_max_angle, &s.tri_gamma, &s.tri_aspect}) v->reserve(ne);
  }
  stats.elements = ne;
  stats.chamber_elements = 0;
  for (Zone z : mesh.zones) stats.chamber_elements += z == Zone::kChamber;
  (quad ? stats.quads : stats.triangles) = ne;
  if (quad) {
    measure_in_blocks<QuadMetrics>(
        mesh, parallel, cancel, stats, info,
        [&](const std::array<Vec3, 4>& p, const Vec3& centroid) { return quad_metrics(p, normal_at(centroid)); },
        [&](const QuadMetrics& m) { record_quad(m, stats, s); });
  } else {
    measure_in_blocks<TriangleMetrics>(
        mesh, parallel, cancel, stats, info,
        [&](const std::array<Vec3, 4>& p, const Vec3& centroid) {
          return triangle_metrics(p[0], p[1], p[2], normal_at(centroid));
        },
        [&](const TriangleMetrics& m) { record_triangle(m, stats, s); });
  }
  // Each metric's summary on its own (the exact percentiles are a pass each).
  const std::pair<const std::vector<double>*, MetricSummary*> summaries[] = {
      {&s.tri_min_angle, &stats.triangle.min_angle_deg}, {&s.tri_max_angle, &stats.triangle.max_angle_deg},
      {&s.tri_gamma, &stats.triangle.gamma},             {&s.tri_aspect, &stats.triangle.aspect_ratio},
      {&s.quad_sj, &stats.quad.scaled_jacobian},         {&s.quad_min_angle, &stats.quad.min_angle_deg},
      {&s.quad_max_angle, &stats.quad.max_angle_deg},    {&s.quad_skew, &stats.quad.skew_deg},
      {&s.quad_warp, &stats.quad.warp_deg}};
  run_blocks(parallel, static_cast<int>(std::size(summaries)),
             [&](int i) { summarise(*summaries[i].first, *summaries[i].second); });
  return info;
}

// Running conformity of one zone.
struct ZoneAccumulator {
  std::uint64_t edges = 0, conforming = 0;
  double sum = 0.0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();

  void add(double ratio) {
    ++edges;
    if (ratio >= kConformityLow && ratio <= kConformityHigh) ++conforming;
    sum += ratio;
    min = std::min(min, ratio);
    max = std::max(max, ratio);
  }
  void write(ZoneConformity& z) const {
    z.edges = edges;
    z.conforming = conforming;
    if (edges == 0) return;
    z.mean_ratio = sum / static_cast<double>(edges);
    z.min_ratio = min;
    z.max_ratio = max;
  }
};

// One entry per (element, edge): the edge's larger node and the element.
struct EdgeEntry {
  int hi;
  int element;
};

// Edge entries bucketed by their smaller node (counting sort): bucket n is
// entries[end[n-1] .. end[n]) (from 0 for n = 0).
struct EdgeBuckets {
  std::vector<std::uint32_t> end;  // 32 bits: half the memory traffic of size_t
  std::vector<EdgeEntry> entries;
};

EdgeBuckets bucket_edges(const FaceMesh& mesh, const ElementInfo& info) {
  const int k = mesh.nodes_per_element();
  const std::size_t nn = mesh.nodes.size();
  EdgeBuckets b;
  auto for_each_edge = [&](auto&& visit) {
    for (std::size_t e = 0; e < info.valid.size(); ++e) {
      if (!info.valid[e]) continue;
      const int* v = &mesh.elements[e * static_cast<std::size_t>(k)];
      for (int i = 0; i < k; ++i) {
        const int a = v[i], c = v[(i + 1) % k];
        if (a != c) visit(std::min(a, c), std::max(a, c), static_cast<int>(e));
      }
    }
  };
  // Count into end[lo + 1], prefix-sum to bucket starts, then fill with a
  // post-increment: each start walks to its bucket's end, no cursor array.
  std::vector<std::uint32_t>& pos = b.end;
  pos.assign(nn + 1, 0);
  for_each_edge([&](int lo, int, int) { ++pos[static_cast<std::size_t>(lo) + 1]; });
  std::partial_sum(pos.begin(), pos.end(), pos.begin());
  b.entries.resize(pos[nn]);
  for_each_edge([&](int lo, int hi, int e) { b.entries[pos[static_cast<std::size_t>(lo)]++] = {hi, e}; });
  pos.pop_back();
  return b;
}

// One unique edge as the edge pass records it.
struct EdgeFigure {
  int lo, hi, element;  // element: one element that has it
  int uses;             // elements that have it
  int sized;            // of them, those with a size
  bool in_chamber;
  double ratio;         // length / target; NaN when unsized
  double s_min, s_max;  // sizes of its elements
};

void measure_edges(const FaceMesh& mesh, const std::function<double(const Vec3&)>& target,
                   const ElementInfo& info, QualityStats& stats, const CancelToken* cancel,
                   const ParallelRunner& parallel) {
  EdgeBuckets b = bucket_edges(mesh, info);
  const bool has_ids = mesh.node_ids.size() == mesh.nodes.size();
  auto id_of = [&](int n) -> std::int64_t { return has_ids ? mesh.node_ids[static_cast<std::size_t>(n)] : n; };
  auto chamber_of = [&](int e) {
    return static_cast<std::size_t>(e) < mesh.zones.size() && mesh.zones[static_cast<std::size_t>(e)] == Zone::kChamber;
  };
  // The edges of the buckets [lo0, lo1), in order.
  auto figure = [&](std::size_t lo0, std::size_t lo1, std::vector<EdgeFigure>& out) {
    out.clear();
    for (std::size_t lo = lo0; lo < lo1; ++lo) {
      const auto first = b.entries.begin() + static_cast<std::ptrdiff_t>(lo == 0 ? 0 : b.end[lo - 1]);
      const auto last = b.entries.begin() + static_cast<std::ptrdiff_t>(b.end[lo]);
      std::sort(first, last, [](const EdgeEntry& x, const EdgeEntry& y) { return x.hi < y.hi; });
      for (auto g = first; g != last;) {
        EdgeFigure f{static_cast<int>(lo), g->hi, g->element, 0, 0, false, kNaN,
                     std::numeric_limits<double>::infinity(), 0.0};
        auto g_end = g;
        for (; g_end != last && g_end->hi == g->hi; ++g_end) {
          ++f.uses;
          f.in_chamber = f.in_chamber || chamber_of(g_end->element);
          const double s = info.size[static_cast<std::size_t>(g_end->element)];
          if (std::isnan(s)) continue;
          ++f.sized;
          f.s_min = std::min(f.s_min, s);
          f.s_max = std::max(f.s_max, s);
        }
        const Vec3& a = mesh.nodes[lo];
        const Vec3& c = mesh.nodes[static_cast<std::size_t>(g->hi)];
        const double t = target(0.5 * (a + c));
        if (std::isfinite(t) && t > 0.0) f.ratio = (c - a).norm() / t;
        out.push_back(f);
        g = g_end;
      }
    }
  };
  ZoneAccumulator chamber, far_field;
  auto record = [&](const EdgeFigure& f) {
    if (std::isnan(f.ratio)) {
      ++stats.unsized_edges;
    } else {
      (f.in_chamber ? chamber : far_field).add(f.ratio);
    }
    if (f.uses == 1) {
      const std::int64_t ia = id_of(f.lo), ic = id_of(f.hi);
      stats.seams[{std::min(ia, ic), std::max(ia, ic)}] =
          SeamEdge{f.ratio, info.size[static_cast<std::size_t>(f.element)], f.in_chamber};
    } else if (f.sized >= 2) {
      ++stats.neighbour_pairs;
      stats.max_neighbour_size_ratio = std::max(stats.max_neighbour_size_ratio, f.s_max / f.s_min);
    }
  };
  // In blocks of smaller nodes (the target look-up is most of the cost).
  std::vector<std::vector<EdgeFigure>> figures(kMeasureBatch);
  run_in_order(
      parallel, b.end.size(), kMeasureBlock, kMeasureBatch,
      [&](std::size_t slot, std::size_t lo, std::size_t hi) { figure(lo, hi, figures[slot]); },
      [&](std::size_t slot, std::size_t, std::size_t) {
        for (const EdgeFigure& f : figures[slot]) record(f);
      },
      stopping(cancel));
  chamber.write(stats.chamber);
  far_field.write(stats.far_field);
}

}  // namespace

QualityStats measure_quality(const FaceMesh& mesh, const std::function<double(const Vec3&)>& target,
                             const std::function<Vec3(const Vec3&)>& normal_at, const CancelToken* cancel,
                             const ParallelRunner& parallel) {
  QualityStats stats;
  const ElementInfo info = measure_elements(mesh, normal_at, stats, cancel, parallel);
  if (cancel != nullptr && !cancel->check().ok()) return stats;
  measure_edges(mesh, target, info, stats, cancel, parallel);
  return stats;
}

}  // namespace bicameral
