// File: chamber_size_field.cpp
#include "core/sizing/chamber_size_field.h"

#include <algorithm>
#include <cmath>

#include "core/sizing/combined_size.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {

bool has_layers(const LocalControl& c, ElementType element) {
  if (c.layer_function != LayerFunction::kConstant || c.layer_count != 0) return true;
  return c.kind != SourceKind::kFacePoint && c.chamber_end_size > 0 && square_cells(c, element);
}

double LayeredLaw::boundary_spacing(double d) const {
  if (d > radius()) return beyond->size_at(d);
  // Graded quad chambers lay cells that split into two rows of quads; an
  // even quad chamber's layers are the quads' rings themselves.
  return fronts.gap_at(d) / (quads && polar ? kQuadTriangleFactor : 1.0);
}

double LayeredLaw::size_inside(double d) const {
  const auto& r = layers.radii;
  const auto& s = layers.sizes;
  if (rows) return polar_rows_spacing(*rows, layers, d);
  const std::size_t j = std::lower_bound(r.begin(), r.end(), d) - r.begin();
  if (polar) {
    // A ring cell's radial and tangential sides (cells_per_turn round a
    // full turn; a boundary source's sector keeps the proportion); the
    // core's kites: r_1.
    const double split = quads ? 1 / kQuadTriangleFactor : 1.0;
    if (j == 0) return split * r[0];
    const double radial = r[j] - r[j - 1], tangential = 2 * M_PI * d / cells_per_turn;
    return split * std::sqrt(radial * tangential);
  }
  if (square) return j == 0 ? r[0] : r[j] - r[j - 1];  // even: the quads' (or right triangles') side
  if (j == 0) return s[0];
  const double u = (d - r[j - 1]) / (r[j] - r[j - 1]);
  return (1 - u) * s[j - 1] + u * s[j];
}

absl::StatusOr<LayeredLaw> layered_law(const LocalControl& c, const EdgeSizeLaw& requested, ElementType element) {
  LayeredLaw out;
  out.square = square_cells(c, element);
  out.quads = element == ElementType::kQuad;
  out.polar = out.square && graded_layers(c.layer_function, c.chamber_end_size);
  auto layers = control_layers(c, element);
  if (!layers.ok()) return layers.status();
  out.layers = *std::move(layers);
  out.cells_per_turn = polar_cells_per_turn(c.kind, out.layers);
  if (out.square && !out.polar) {
    // Even square cells: R / N apart (in a quad face the quads' side; the
    // lattice lays cells of twice that).
    for (std::size_t k = 0; k < out.layers.sizes.size(); ++k)
      out.layers.sizes[k] = out.layers.radii[k] - (k > 0 ? out.layers.radii[k - 1] : 0.0);
  }
  if (!out.square) out.rows = polar_rows_plan(out.layers);
  out.fronts = chamber_fronts(out.layers, out.square, out.cells_per_turn);
  EdgeSizeLawParams p = requested.params();
  // Outside R the law continues from the outermost front's spacing (for
  // polar rings, the rim's cells).
  const double rim = out.layers.radii.back();
  p.local_size = out.polar  ? M_PI * rim / out.cells_per_turn / (out.quads ? kQuadTriangleFactor : 1.0)
                 : out.rows ? polar_rows_spacing(*out.rows, out.layers, rim)
                            : out.layers.sizes.back();
  p.chamber_end_size.reset();
  auto law = EdgeSizeLaw::create(p);
  if (!law.ok()) return law.status();
  out.beyond = *law;
  return out;
}

absl::StatusOr<std::unique_ptr<ChamberSizeField>> ChamberSizeField::create(const SizingRequest& sizing,
                                                                          const std::vector<EdgeSizeLaw>& laws,
                                                                          const std::vector<Vec3>& sources) {
  bool any = false;
  for (const LocalControl& c : sizing.local_controls) any = any || has_layers(c, sizing.element_type);
  if (!any) return std::unique_ptr<ChamberSizeField>();
  std::unique_ptr<ChamberSizeField> f(new ChamberSizeField());
  f->global_size_ = sizing.global_size;
  for (std::size_t i = 0; i < sizing.local_controls.size() && i < laws.size(); ++i) {
    const LocalControl& c = sizing.local_controls[i];
    f->sources_.push_back(sources[i]);
    if (!has_layers(c, sizing.element_type)) {
      f->laws_.push_back(laws[i]);
      f->layered_of_.push_back(nullptr);
      f->reach_.push_back(laws[i].reaches_global_at());
      continue;
    }
    auto layered = layered_law(c, laws[i], sizing.element_type);
    if (!layered.ok()) return layered.status();
    auto owned = std::make_unique<LayeredLaw>(*std::move(layered));
    f->laws_.push_back(*owned->beyond);
    f->reach_.push_back(owned->beyond->reaches_global_at());
    f->layered_of_.push_back(owned.get());
    f->layered_.push_back(std::move(owned));
  }
  return f;
}

double ChamberSizeField::size_of(std::size_t k, const Vec3& p) const {
  const double d = (p - sources_[k]).norm();
  const LayeredLaw* l = layered_of_[k];
  if (l != nullptr && d <= l->radius()) return l->size_inside(d);
  return d < reach_[k] ? laws_[k].size_at(d) : global_size_;
}

double ChamberSizeField::size_at(const Vec3& p) const {
  SizeCombiner combiner(global_size_);
  for (std::size_t k = 0; k < laws_.size(); ++k) combiner.add(size_of(k, p));
  return combiner.result();
}

double ChamberSizeField::finest_refining_without(const Vec3& p, std::size_t control) const {
  double fine = INFINITY;
  for (std::size_t k = 0; k < laws_.size(); ++k) {
    if (k == control) continue;
    const double h = size_of(k, p);
    if (h < global_size_) fine = std::min(fine, h);
  }
  return fine;
}

}  // namespace bicameral
