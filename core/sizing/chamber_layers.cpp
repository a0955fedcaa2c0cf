// File: chamber_layers.cpp
#include "core/sizing/chamber_layers.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {
namespace {

// Node spacing along a front per unit of layer thickness. An isosceles
// triangle of base b and height t has all angles >= 50° for b/t in
// [0.93, 1.68]; a front between layers of thickness t1 and t2 serves both
// at b = 1.2·sqrt(t1·t2), the middle of that range (geometric mean) for
// thickness ratios up to about 1.8 (equilateral: 1.155).
constexpr double kSpacingPerThickness = 1.2;

// Layer count for a profile whose mean thickness is `mean`.
absl::StatusOr<int> count_for(double radius, double mean, int requested) {
  if (requested > 0) return std::min(requested, kMaxChamberLayers);
  const double n = std::round(radius / mean);
  if (!(n <= kMaxChamberLayers))
    return absl::ResourceExhaustedError(absl::StrFormat(
        "a chamber of radius %g with layers about %g thick needs more than %d layers", radius, mean,
        kMaxChamberLayers));
  return std::max(1, static_cast<int>(n));
}

// Thickness profile of the shaped functions on u in [0, 1].
double shape_of(LayerFunction f, double u) {
  switch (f) {
    case LayerFunction::kRamp: return u;
    case LayerFunction::kSinusoidal: return 0.5 * (1 - std::cos(M_PI * u));
    case LayerFunction::kParabolic: return u * u;
    case LayerFunction::kConstant:
    case LayerFunction::kFibonacci:
    case LayerFunction::kExplicit: return 0;
  }
  return 0;
}

absl::StatusOr<std::vector<double>> thicknesses(const LayerRequest& c) {
  const double R = c.radius, s = c.size;
  std::vector<double> t;
  switch (c.function) {
    case LayerFunction::kConstant: {
      if (c.end_size > 0) {
        // g(r) linear from s to end_size: each layer as thick as g at its middle.
        const double slope = (c.end_size - s) / R;
        double r = 0;
        for (int k = 0; r < R && k < kMaxChamberLayers; ++k) {
          const double g0 = s + slope * r;
          // Spacing g(r + t/2) along the front, so t = g(r + t/2) / kSpacingPerThickness,
          // solved for t; a steep g (|slope| >= 1) takes g(r).
          const double q = 1 / kSpacingPerThickness;
          t.push_back(std::abs(slope) < 1 ? q * g0 / (1 - 0.5 * q * slope) : q * g0);
          r += t.back();
        }
        if (r < R) return absl::ResourceExhaustedError("the chamber size function needs too many layers");
        break;
      }
      auto n = count_for(R, s, c.count);
      if (!n.ok()) return n.status();
      t.assign(*n, R / *n);
      break;
    }
    case LayerFunction::kRamp:
    case LayerFunction::kSinusoidal:
    case LayerFunction::kParabolic: {
      const double e = c.end_size > 0 ? c.end_size : 3 * s;
      // Mean of s + (e - s)·shape(u) over u: 1/2 for ramp and sinusoidal, 1/3 parabolic.
      const double mean = s + (e - s) * (c.function == LayerFunction::kParabolic ? 1.0 / 3 : 0.5);
      auto n = count_for(R, mean, c.count);
      if (!n.ok()) return n.status();
      for (int k = 0; k < *n; ++k)
        t.push_back(s + (e - s) * shape_of(c.function, *n == 1 ? 0.0 : k / (*n - 1.0)));
      break;
    }
    case LayerFunction::kFibonacci: {
      int n = c.count;
      if (n <= 0) {
        // As many layers as make the first one closest to s_l.
        double sum = 2, best = std::abs(R / 2 - s), a = 1, b = 1;
        n = 2;
        for (int k = 3; k < 90; ++k) {
          const double next = a + b;
          a = b, b = next, sum += next;
          if (std::abs(R / sum - s) < best) best = std::abs(R / sum - s), n = k;
        }
      }
      n = std::min(n, 90);  // F_90 is near the top of exact doubles
      double a = 0, b = 1;
      for (int k = 0; k < n; ++k) {
        t.push_back(b);
        const double next = a + b;
        a = b, b = next;
      }
      break;
    }
    case LayerFunction::kExplicit: {
      double previous = 0;
      for (double r : c.radii) {
        if (!std::isfinite(r) || r <= previous || r > R * (1 + 1e-12))
          return absl::InvalidArgumentError(
              absl::StrFormat("layer radius %g must be increasing within (0, %g]", r, R));
        t.push_back(r - previous);
        previous = r;
      }
      if (t.size() > static_cast<std::size_t>(kMaxChamberLayers))
        return absl::ResourceExhaustedError("too many explicit layer radii");
      return t;  // not rescaled
    }
  }
  // Fill R exactly.
  double sum = 0;
  for (double x : t) sum += x;
  for (double& x : t) x *= R / sum;
  return t;
}

}  // namespace

absl::StatusOr<ChamberLayers> chamber_layers(const LayerRequest& chamber) {
  if (!std::isfinite(chamber.radius) || chamber.radius <= 0 || !std::isfinite(chamber.size) || chamber.size <= 0)
    return absl::InvalidArgumentError(
        absl::StrFormat("chamber radius %g and size %g must be finite and > 0", chamber.radius, chamber.size));
  auto t = thicknesses(chamber);
  if (!t.ok()) return t.status();
  ChamberLayers out;
  double r = 0;
  for (std::size_t k = 0; k < t->size(); ++k) {
    r += (*t)[k];
    out.radii.push_back(r);
    out.sizes.push_back(kSpacingPerThickness * (k + 1 < t->size() ? std::sqrt((*t)[k] * (*t)[k + 1]) : (*t)[k]));
  }
  if (chamber.function != LayerFunction::kExplicit) out.radii.back() = chamber.radius;
  return out;
}

int polar_cells_per_turn(SourceKind kind, const ChamberLayers& layers) {
  if (kind == SourceKind::kFaceVertex) return kWideCellsPerTurn;
  return check_polar_quad_fit(layers, 2 * M_PI, kPolarQuadSectors).ok() ? kPolarQuadSectors : kWideCellsPerTurn;
}

int polar_ring_sectors(double opening, int cells_per_turn) {
  const int m = 2 * static_cast<int>(std::lround(0.5 * cells_per_turn * opening / (2 * M_PI)));
  return std::max(2, m);
}

absl::Status check_polar_quad_fit(const ChamberLayers& layers, double opening, int sectors) {
  int worst_layer = 0;
  double worst = 1;  // tangential / radial side
  for (std::size_t k = 1; k < layers.radii.size(); ++k) {
    const double t = layers.radii[k] - layers.radii[k - 1];
    // The ring's quads at its inner and at its outer front.
    for (double r : {layers.radii[k - 1], layers.radii[k]}) {
      const double aspect = (opening * r / (2 * sectors)) / (0.5 * t);
      if (worst_layer == 0 || std::abs(std::log(aspect)) > std::abs(std::log(worst)))
        worst_layer = static_cast<int>(k) + 1, worst = aspect;
    }
  }
  if (std::abs(std::log(worst)) <= std::log(kPolarQuadMaxAspect)) return absl::OkStatus();
  return absl::UnimplementedError(absl::StrFormat(
      "a graded quad chamber is laid as polar rings of %d cells over %.0f degrees, and layer %d would give quads "
      "%.2f times as wide as thick (%.2f to %g are built); layers that thicken about as fast as their radius fit "
      "(Fibonacci), or use layers.count for square layers",
      sectors, opening * 180 / M_PI, worst_layer, worst, 1 / kPolarQuadMaxAspect, kPolarQuadMaxAspect));
}

absl::StatusOr<ChamberLayers> control_layers(const LocalControl& control, ElementType element) {
  const double scale = triangle_size_factor(element);
  LayerRequest r;
  r.radius = control.radius;
  r.size = scale * control.local_size;
  r.end_size = scale * control.chamber_end_size;
  r.function = control.layer_function;
  r.count = control.layer_count;
  r.radii = control.layer_radii;
  return chamber_layers(r);
}

namespace {

// The smallest angle of an isosceles triangle of base b and height h.
double isosceles_min_angle(double b, double h) {
  if (!(h > 0)) return 0;
  return std::min(2 * std::atan(0.5 * b / h), std::atan(2 * h / b)) * 180 / M_PI;
}

// The smallest angle between two staggered circles of n nodes, radius ratio q.
double staggered_min_angle(int n, double q) {
  const double s = std::sin(M_PI / n), c = std::cos(M_PI / n);
  return std::min(isosceles_min_angle(2 * s, q - c), isosceles_min_angle(2 * q * s, q * c - 1));
}

}  // namespace

std::optional<PolarRowsPlan> polar_rows_plan(const ChamberLayers& layers) {
  const auto& r = layers.radii;
  if (r.size() < 2) return std::nullopt;
  // Even layers are a lattice's rows (6k nodes on front k), never circles
  // of one node count, however thick their ratio.
  bool even = true;
  for (std::size_t k = 1; k < r.size(); ++k) even = even && std::abs(r[k] - r[k - 1] - r[0]) <= 1e-9 * r[0];
  if (even) return std::nullopt;
  int thick = 0;
  for (std::size_t k = 1; k < r.size(); ++k) thick += r[k] / r[k - 1] > kMaxRowRatio;
  if (2 * thick < static_cast<int>(r.size()) - 1) return std::nullopt;
  PolarRowsPlan plan;
  std::vector<double> ratios;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double q = r[k] / r[k - 1];
    const int j = std::max(1, static_cast<int>(std::ceil(std::log(q) / std::log(kMaxRowRatio) - 1e-9)));
    for (int i = 1; i <= j; ++i) {
      plan.rows.push_back(i == j ? r[k] : r[k - 1] * std::pow(q, static_cast<double>(i) / j));
      plan.layer.push_back(static_cast<int>(k) + 1);
      ratios.push_back(std::pow(q, 1.0 / j));
    }
  }
  // n: the most rows at 50°, then the best worst row.
  double best_worst = -1;
  int best_good = -1;
  for (int n = 6; n <= 256; ++n) {
    int good = 0;
    double worst = 90;
    for (double q : ratios) {
      const double a = staggered_min_angle(n, q);
      good += a >= 50, worst = std::min(worst, a);
    }
    if (good > best_good || (good == best_good && worst > best_worst)) best_good = good, best_worst = worst, plan.nodes = n;
  }
  plan.core_rings = std::max(1, static_cast<int>(std::lround(plan.nodes / 6.0)));
  return plan;
}

double polar_rows_spacing(const PolarRowsPlan& plan, const ChamberLayers& layers, double d) {
  const double core = layers.radii[0] / plan.core_rings;
  return d <= layers.radii[0] ? core : std::max(core, 2 * M_PI * d / plan.nodes);
}

double ChamberFronts::gap_at(double d) const {
  const std::size_t k = std::lower_bound(radii.begin(), radii.end(), d) - radii.begin();
  if (k >= radii.size()) return radii.size() >= 2 ? radii.back() - radii[radii.size() - 2] : radii.back();
  return radii[k] - (k > 0 ? radii[k - 1] : 0.0);
}

bool staggered_fronts(const ChamberLayers& layers) { return polar_rows_plan(layers).has_value(); }

ChamberFronts chamber_fronts(const ChamberLayers& layers, bool square_cells, int cells_per_turn) {
  ChamberFronts out;
  const auto& r = layers.radii;
  if (square_cells || !staggered_fronts(layers)) {
    out.radii = r;
    for (std::size_t k = 0; k < r.size(); ++k)
      out.spacing.push_back(square_cells ? M_PI * r[k] / cells_per_turn : layers.sizes[k]);
    return out;
  }
  for (int k = 1; k <= kStaggeredCoreFronts; ++k) out.radii.push_back(r[0] * k / kStaggeredCoreFronts);
  for (std::size_t k = 1; k < r.size(); ++k) {
    double from = r[k - 1], q = r[k] / r[k - 1];
    if (k == 1 && q >= 1.2 * kStaggeredSeamStep) {
      from *= kStaggeredSeamStep;
      out.radii.push_back(from);
      q = r[k] / from;
    }
    const int steps = std::max(1, static_cast<int>(std::lround(std::log(q) / std::log(kStaggeredStep))));
    for (int i = 1; i <= steps; ++i) out.radii.push_back(i == steps ? r[k] : from * std::pow(q, double(i) / steps));
  }
  out.spacing.push_back(out.radii[0]);
  for (std::size_t k = 1; k < out.radii.size(); ++k) out.spacing.push_back(out.radii[k] - out.radii[k - 1]);
  return out;
}

}  // namespace bicameral
