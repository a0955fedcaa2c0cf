// File: residual_size_field.cpp
// Two marching passes and the look-up of the residual size field (see
// residual_size_field.h). The first background is coarse (spacing 2·s_g
// away from the loops); its field then spaces the second background at
// twice the field, which is fine where the sizes are small and coarse where
// they are large: the interpolation error follows the field, and the
// background costs about a quarter of the final mesh's points or fewer.
#include "core/residual/residual_size_field.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/geom/predicates.h"
#include "core/mesh/status_macros.h"
#include "core/residual/march_sizes.h"

namespace bicameral {
namespace {

// Background spacing / target size.
constexpr double kBackgroundFactor = 2.0;

class ScaledField final : public SizeField2 {
 public:
  ScaledField(const ResidualSizeField& f, double factor) : f_(f), factor_(factor) {}
  double size_at(const Vec2& p) const override { return factor_ * f_.residual_size_at(p); }

 private:
  const ResidualSizeField& f_;
  double factor_;
};

absl::Status check_inputs(const PlanarDomain& domain, const std::vector<double>& node_sizes, double global_size,
                          double beta) {
  if (node_sizes.size() != domain.points.size())
    return absl::InvalidArgumentError(
        absl::StrCat("residual size field: ", node_sizes.size(), " node sizes for ", domain.points.size(), " points"));
  for (std::size_t v = 0; v < node_sizes.size(); ++v)
    if (!(node_sizes[v] > 0.0) || !std::isfinite(node_sizes[v]))
      return absl::InvalidArgumentError(absl::StrCat("residual size field: node size ", node_sizes[v], " at point ", v));
  if (!(global_size > 0.0) || !std::isfinite(global_size))
    return absl::InvalidArgumentError(absl::StrCat("residual size field: global size ", global_size));
  if (!(beta > 1.0) || !std::isfinite(beta))
    return absl::InvalidArgumentError(absl::StrCat("residual size field: beta ", beta, " (must be > 1)"));
  return absl::OkStatus();
}

// Loop nodes start at their spacing (capped at s_g), new points at s_g;
// every vertex at most at the sources' size there. With a scale (surface
// length per chart length at each vertex) in surface units.
std::vector<double> initial_sizes(const BackgroundMesh& mesh, const std::vector<double>& node_sizes, double sg,
                                  const SizeField2* sources, const std::vector<double>* scale) {
  const auto to_surface = [&](std::size_t v, double h) { return scale != nullptr ? h * (*scale)[v] : h; };
  std::vector<double> h(mesh.points.size(), sg);
  for (std::size_t v = 0; v < node_sizes.size(); ++v) h[v] = std::min(to_surface(v, node_sizes[v]), sg);
  if (sources != nullptr)
    for (std::size_t v = 0; v < h.size(); ++v) {
      const double s = sources->size_at(mesh.points[v]);
      if (s > 0 && std::isfinite(s)) h[v] = std::min(h[v], to_surface(v, s));
    }
  return h;
}

// The chart's stretch at every background vertex (empty without a chart).
std::vector<double> vertex_scales(const BackgroundMesh& mesh, const FaceChart* chart) {
  std::vector<double> scale;
  if (chart == nullptr) return scale;
  scale.reserve(mesh.points.size());
  for (const Vec2& p : mesh.points) scale.push_back(std::max(chart->stretch_at(p), 1e-12));
  return scale;
}

// Marches one background's sizes (and sets the look-up's cap, in chart
// units); with a chart, on the surface, and back to chart sizes after.
absl::Status march(const BackgroundMesh& mesh, const std::vector<double>& node_sizes, double sg,
                   const SizeField2* sources, const FaceChart* chart, double g, const CancelToken* cancel,
                   std::vector<double>* sizes, double* cap) {
  const std::vector<double> scale = vertex_scales(mesh, chart);
  const std::vector<double>* surface = scale.empty() ? nullptr : &scale;
  *sizes = initial_sizes(mesh, node_sizes, sg, sources, surface);
  BICAMERAL_RETURN_IF_ERROR(march_sizes(mesh, g, sizes, cancel, surface));
  *cap = sg;
  if (surface != nullptr) {
    for (std::size_t v = 0; v < sizes->size(); ++v) (*sizes)[v] /= scale[v];
    *cap = sg / *std::min_element(scale.begin(), scale.end());
  }
  return absl::OkStatus();
}

}  // namespace

// Square cells of about two background triangles each over the bounding box
// (sized by its area, so a long thin domain gets as many cells as a square
// one: sized by its length and capped per axis, a domain 7.8 million long
// and 80 wide had every triangle in one row of cells and each look-up walked
// thousands of them); each lists the triangles whose bounding box meets it
// (CSR), so a look-up has a start for its walk and, when the walk is
// blocked by a hole or slot, a short list to scan.
void ResidualSizeField::build_grid() {
  Vec2 lo = mesh_.points[0], hi = mesh_.points[0];
  for (const Vec2& p : mesh_.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int nt = static_cast<int>(mesh_.triangles.size());
  const double wanted = std::max(1.0, 0.5 * nt);
  const Vec2 extent = hi - lo;
  origin_ = lo;
  cell_ = std::max({std::sqrt(extent.x() * extent.y() / wanted), extent.maxCoeff() / wanted, 1e-300});
  nx_ = static_cast<int>(std::clamp(extent.x() / cell_ + 1, 1.0, wanted + 1));
  ny_ = static_cast<int>(std::clamp(extent.y() / cell_ + 1, 1.0, wanted + 1));
  const auto cells = [&](int t, int* i0, int* i1, int* j0, int* j1) {
    const auto& tr = mesh_.triangles[t];
    Vec2 a = mesh_.points[tr[0]], b = a;
    for (int k = 1; k < 3; ++k) a = a.cwiseMin(mesh_.points[tr[k]]), b = b.cwiseMax(mesh_.points[tr[k]]);
    *i0 = cell_x(a.x()), *i1 = cell_x(b.x()), *j0 = cell_y(a.y()), *j1 = cell_y(b.y());
  };
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  int i0, i1, j0, j1;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int t = 0; t < nt; ++t) {
      cells(t, &i0, &i1, &j0, &j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
          if (pass == 0) ++cell_start_[c + 1];
          else cell_items_[fill[c]++] = t;
        }
    }
    if (pass == 0) {
      for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
      cell_items_.resize(cell_start_.back());
    }
  }
}

int ResidualSizeField::cell_x(double x) const { return std::clamp(static_cast<int>((x - origin_.x()) / cell_), 0, nx_ - 1); }
int ResidualSizeField::cell_y(double y) const { return std::clamp(static_cast<int>((y - origin_.y()) / cell_), 0, ny_ - 1); }

// The smallest barycentric coordinate of p in t (>= 0: p in t's closure).
double ResidualSizeField::inside_margin(int t, const Vec2& p, int* exit) const {
  const auto& tr = mesh_.triangles[t];
  const Vec2& a = mesh_.points[tr[0]];
  const Vec2& b = mesh_.points[tr[1]];
  const Vec2& c = mesh_.points[tr[2]];
  const double area = signed_area2(a, b, c);
  const double w[3] = {signed_area2(p, b, c) / area, signed_area2(a, p, c) / area, signed_area2(a, b, p) / area};
  int k = w[0] <= w[1] && w[0] <= w[2] ? 0 : (w[1] <= w[2] ? 1 : 2);
  if (exit != nullptr) *exit = k;
  return w[k];
}

// A visibility walk from the cell's first triangle (through the most
// violated edge; the background is constrained Delaunay, where such walks
// end); if a hole or slot blocks it, the cell's triangles are scanned for
// the one holding p, or, for p outside the domain, the nearest by margin.
int ResidualSizeField::locate(const Vec2& p) const {
  const std::size_t c = static_cast<std::size_t>(cell_y(p.y())) * nx_ + cell_x(p.x());
  int t = cell_start_[c] < cell_start_[c + 1] ? cell_items_[cell_start_[c]] : 0;
  const int max_steps = 4 * (nx_ + ny_) + 64;
  for (int step = 0; step < max_steps; ++step) {
    int exit;
    if (inside_margin(t, p, &exit) >= 0.0) return t;
    const int u = mesh_.neighbours[t][exit];
    if (u < 0) break;
    t = u;
  }
  int best = t;
  double best_margin = inside_margin(t, p, nullptr);
  for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const double m = inside_margin(cell_items_[k], p, nullptr);
    if (m > best_margin) best_margin = m, best = cell_items_[k];
    if (m >= 0.0) break;
  }
  return best;
}

// Linear interpolation of the marched sizes in the triangle holding p
// (weights clamped to it for a point just outside the domain). Continuous,
// equal to the march at the background vertices; between them it can be
// steeper than ln(beta) by the interpolation error of a cone (up to ~15%
// across an equilateral triangle): the H-shock bound holds within
// beta + 10%. Marching on inside each triangle would be graded there but
// discontinuous across coarse triangles (NOTES.md).
double ResidualSizeField::residual_size_at(const Vec2& p) const {
  const auto& tr = mesh_.triangles[locate(p)];
  const Vec2& a = mesh_.points[tr[0]];
  const Vec2& b = mesh_.points[tr[1]];
  const Vec2& c = mesh_.points[tr[2]];
  const double area = signed_area2(a, b, c);
  double w[3] = {signed_area2(p, b, c) / area, signed_area2(a, p, c) / area, signed_area2(a, b, p) / area};
  double sum = 0.0;
  for (double& x : w) x = std::max(x, 0.0), sum += x;
  if (!(sum > 0.0)) return global_size_;
  const double h = (w[0] * sizes_[tr[0]] + w[1] * sizes_[tr[1]] + w[2] * sizes_[tr[2]]) / sum;
  return std::min(h, global_size_);
}

double ResidualSizeField::size_at(const Vec2& p) const {
  const double h = residual_size_at(p);
  return analytic_ != nullptr ? std::min(h, analytic_->size_at(p)) : h;
}

absl::StatusOr<ResidualSizeField> build_residual_size_field(const PlanarDomain& domain,
                                                            const std::vector<double>& node_sizes,
                                                            const SizeField2* analytic, double global_size,
                                                            double beta, const CancelToken* cancel,
                                                            const SizeField2* sources, const FaceChart* chart) {
  BICAMERAL_RETURN_IF_ERROR(check_inputs(domain, node_sizes, global_size, beta));
  const double g = std::log(beta);
  ResidualSizeField coarse;
  coarse.gradient_ = g;
  // The coarse background is spaced by the chart's loosest cap: with a
  // chart, s_g at the least stretched loop node.
  double far_size = global_size;
  if (chart != nullptr) {
    double smallest = INFINITY;
    for (const Vec2& p : domain.points) smallest = std::min(smallest, chart->stretch_at(p));
    far_size = global_size / std::max(smallest, 1e-12);
  }
  std::vector<double> spacing(node_sizes.size());
  for (std::size_t v = 0; v < spacing.size(); ++v) spacing[v] = kBackgroundFactor * std::min(node_sizes[v], far_size);
  const UniformSizeField2 far(kBackgroundFactor * far_size);
  BICAMERAL_ASSIGN_OR_RETURN(coarse.mesh_, build_background_mesh(domain, spacing, far, cancel));
  BICAMERAL_RETURN_IF_ERROR(march(coarse.mesh_, node_sizes, global_size, sources, chart, g, cancel, &coarse.sizes_,
                                  &coarse.global_size_));
  coarse.build_grid();
  ResidualSizeField fine;
  fine.gradient_ = g;
  fine.analytic_ = analytic;
  const ScaledField graded(coarse, kBackgroundFactor);
  BICAMERAL_ASSIGN_OR_RETURN(fine.mesh_, build_background_mesh(domain, spacing, graded, cancel));
  BICAMERAL_RETURN_IF_ERROR(
      march(fine.mesh_, node_sizes, global_size, sources, chart, g, cancel, &fine.sizes_, &fine.global_size_));
  fine.build_grid();
  return fine;
}

}  // namespace bicameral
