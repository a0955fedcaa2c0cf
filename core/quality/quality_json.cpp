// File: quality_json.cpp
// QualityStats → JSON report (layout in quality_json.h).
#include "core/quality/quality_json.h"

namespace bicameral {
namespace {

using nlohmann::json;

json summary_json(const MetricSummary& m) {
  if (m.count == 0) {
    return {{"count", 0}, {"min", nullptr}, {"p1", nullptr}, {"mean", nullptr}, {"p99", nullptr}, {"max", nullptr}};
  }
  return {{"count", m.count}, {"min", m.min}, {"p1", m.p1}, {"mean", m.mean}, {"p99", m.p99}, {"max", m.max}};
}

json histogram_json(const Histogram& h) {
  return {{"lo", h.lo}, {"hi", h.hi}, {"bin_width", h.bin_width()}, {"counts", h.counts}};
}

json zone_json(const ZoneConformity& z) {
  json j = {{"edges", z.edges}, {"conforming", z.conforming}};
  const bool empty = z.edges == 0;
  j["share"] = empty ? json(nullptr) : json(z.share());
  j["mean_ratio"] = empty ? json(nullptr) : json(z.mean_ratio);
  j["min_ratio"] = empty ? json(nullptr) : json(z.min_ratio);
  j["max_ratio"] = empty ? json(nullptr) : json(z.max_ratio);
  return j;
}

}  // namespace

nlohmann::json to_json(const QualityStats& s) {
  json j;
  j["elements"] = s.elements;
  j["triangles"] = s.triangles;
  j["quads"] = s.quads;
  j["inverted"] = s.inverted;
  j["degenerate"] = s.degenerate;
  j["percentiles"] = s.percentiles_exact ? "exact" : "binned";
  j["triangle"] = {
      {"min_angle_deg", summary_json(s.triangle.min_angle_deg)},
      {"max_angle_deg", summary_json(s.triangle.max_angle_deg)},
      {"gamma", summary_json(s.triangle.gamma)},
      {"aspect_ratio", summary_json(s.triangle.aspect_ratio)},
      {"min_angle_histogram", histogram_json(s.triangle.min_angle_histogram)},
      {"gamma_histogram", histogram_json(s.triangle.gamma_histogram)},
  };
  j["quad"] = {
      {"scaled_jacobian", summary_json(s.quad.scaled_jacobian)},
      {"min_angle_deg", summary_json(s.quad.min_angle_deg)},
      {"max_angle_deg", summary_json(s.quad.max_angle_deg)},
      {"skew_deg", summary_json(s.quad.skew_deg)},
      {"warp_deg", summary_json(s.quad.warp_deg)},
      {"scaled_jacobian_histogram", histogram_json(s.quad.scaled_jacobian_histogram)},
  };
  j["size_conformity"] = {
      {"low", kConformityLow},   {"high", kConformityHigh},          {"chamber", zone_json(s.chamber)},
      {"far_field", zone_json(s.far_field)}, {"unsized_edges", s.unsized_edges},
  };
  j["neighbour_size_ratio"] = {
      {"pairs", s.neighbour_pairs},
      {"max", s.neighbour_pairs == 0 ? json(nullptr) : json(s.max_neighbour_size_ratio)},
  };
  return j;
}

}  // namespace bicameral
