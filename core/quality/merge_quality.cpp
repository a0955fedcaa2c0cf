// File: merge_quality.cpp
// Surface summary from per-face statistics (see merge_quality.h).
#include "core/quality/merge_quality.h"

#include <algorithm>
#include <cmath>

namespace bicameral {
namespace {

bool has_elements(const QualityStats& s) { return s.elements > 0; }

void merge_metric(MetricSummary& total, const MetricSummary& face) {
  if (face.count == 0) return;
  if (total.count == 0) {
    total = face;
    return;
  }
  const double n_t = static_cast<double>(total.count), n_f = static_cast<double>(face.count);
  total.mean = (total.mean * n_t + face.mean * n_f) / (n_t + n_f);
  total.min = std::min(total.min, face.min);
  total.max = std::max(total.max, face.max);
  total.count += face.count;
  total.sketch.merge(face.sketch);
  // The sketch gives the bin centre; the true value cannot lie outside the
  // exact extremes.
  total.p1 = std::clamp(total.sketch.quantile(0.01), total.min, total.max);
  total.p99 = std::clamp(total.sketch.quantile(0.99), total.min, total.max);
}

void merge_zone(ZoneConformity& total, const ZoneConformity& face) {
  if (face.edges == 0) return;
  if (total.edges == 0) {
    total = face;
    return;
  }
  const double n_t = static_cast<double>(total.edges), n_f = static_cast<double>(face.edges);
  total.mean_ratio = (total.mean_ratio * n_t + face.mean_ratio * n_f) / (n_t + n_f);
  total.min_ratio = std::min(total.min_ratio, face.min_ratio);
  total.max_ratio = std::max(total.max_ratio, face.max_ratio);
  total.edges += face.edges;
  total.conforming += face.conforming;
}

// Takes one copy of an edge with this ratio out of a zone's counts and mean.
void remove_edge(ZoneConformity& z, double ratio) {
  if (z.edges == 0) return;
  if (ratio >= kConformityLow && ratio <= kConformityHigh && z.conforming > 0) --z.conforming;
  const double n = static_cast<double>(z.edges);
  z.mean_ratio = z.edges == 1 ? 0.0 : (z.mean_ratio * n - ratio) / (n - 1.0);
  --z.edges;
}

// `total` already holds both copies of a shared edge (its own seam `kept`, and
// the face's `seam`): drop one and compare the element sizes across it.
void join_seam(QualityStats& total, SeamEdge& kept, const SeamEdge& seam) {
  if (std::isnan(seam.ratio) || std::isnan(kept.ratio)) {
    if (total.unsized_edges > 0) --total.unsized_edges;
  } else if (kept.chamber != seam.chamber) {
    remove_edge(total.far_field, kept.chamber ? seam.ratio : kept.ratio);
  } else {
    remove_edge(seam.chamber ? total.chamber : total.far_field, seam.ratio);
  }
  kept.chamber = kept.chamber || seam.chamber;
  if (!std::isnan(kept.element_size) && !std::isnan(seam.element_size)) {
    const double hi = std::max(kept.element_size, seam.element_size);
    const double lo = std::min(kept.element_size, seam.element_size);
    ++total.neighbour_pairs;
    total.max_neighbour_size_ratio = std::max(total.max_neighbour_size_ratio, hi / lo);
  }
}

}  // namespace

void merge_into(QualityStats& total, const QualityStats& face) {
  if (!has_elements(total)) {
    total = face;
    return;
  }
  if (!has_elements(face)) return;
  total.elements += face.elements;
  total.chamber_elements += face.chamber_elements;
  total.triangles += face.triangles;
  total.quads += face.quads;
  total.inverted += face.inverted;
  total.degenerate += face.degenerate;

  TriangleQuality& t = total.triangle;
  merge_metric(t.min_angle_deg, face.triangle.min_angle_deg);
  merge_metric(t.max_angle_deg, face.triangle.max_angle_deg);
  merge_metric(t.gamma, face.triangle.gamma);
  merge_metric(t.aspect_ratio, face.triangle.aspect_ratio);
  t.min_angle_histogram.merge(face.triangle.min_angle_histogram);
  t.gamma_histogram.merge(face.triangle.gamma_histogram);

  QuadQuality& q = total.quad;
  merge_metric(q.scaled_jacobian, face.quad.scaled_jacobian);
  merge_metric(q.min_angle_deg, face.quad.min_angle_deg);
  merge_metric(q.max_angle_deg, face.quad.max_angle_deg);
  merge_metric(q.skew_deg, face.quad.skew_deg);
  merge_metric(q.warp_deg, face.quad.warp_deg);
  q.scaled_jacobian_histogram.merge(face.quad.scaled_jacobian_histogram);

  merge_zone(total.chamber, face.chamber);
  merge_zone(total.far_field, face.far_field);
  total.unsized_edges += face.unsized_edges;
  total.neighbour_pairs += face.neighbour_pairs;
  total.max_neighbour_size_ratio = std::max(total.max_neighbour_size_ratio, face.max_neighbour_size_ratio);

  for (const auto& [key, seam] : face.seams) {
    auto [it, inserted] = total.seams.try_emplace(key, seam);
    if (!inserted) join_seam(total, it->second, seam);
  }
  total.percentiles_exact = false;
}

}  // namespace bicameral
