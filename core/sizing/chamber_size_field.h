// File: chamber_size_field.h
// The size field seen around layered chambers. A chamber with a layer
// function (Fibonacci, ramp, ...) or an explicit layer count spaces its
// fronts by its layers, not by s_l: inside R its size is the spacing of its
// fronts at that radius (chamber_layers.h), and outside R the control's law
// (stage II, then H-shock growth, DESIGN.md §3) continues from the spacing
// of its outermost front instead of from s_l, so the residual grades away
// from the chamber's real edge length. Every other control keeps its law;
// the controls combine as in SourceSizeField (finest wins).
// A triangle chamber laid as polar rows (chamber_layers.h) has their
// spacing. Square cells (quad faces, right-triangle chambers): R / N for
// even layers, and for graded layers (polar rings, chamber_layers.h) the
// geometric mean of a ring cell's radial and tangential side (halved in a
// quad face, whose cells split into 2 x 2 quads).
//
// The same law spaces the boundary at a vertex or edge source
// (LayeredLaw::boundary_spacing, read by core/boundary): inside R the
// edge's nodes are the chamber's fronts, so a graded chamber and its edges
// agree.
// Used for the residual mesher and as the quality stage's target.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/size_field.h"
#include "core/mesh/sizing_request.h"
#include "core/sizing/chamber_layers.h"
#include "core/sizing/edge_size_law.h"

namespace bicameral {

// True when the control's chamber is spaced by layers rather than by the
// edge law's s_l (or g): a layer function or count, or, for square cells
// about a boundary source, a linear g(r) (laid as polar rings).
bool has_layers(const LocalControl& control, ElementType element);

// Square cells: every quad face's chambers, and right-triangle chambers.
inline bool square_cells(const LocalControl& control, ElementType element) {
  return element == ElementType::kQuad || control.triangle_shape == TriangleShape::kRight;
}

// What a layered control asks of the boundary and of the residual.
struct LayeredLaw {
  ChamberLayers layers;  // model units; a quad face's at the cells' (twice the quads') size
  ChamberFronts fronts;  // where its fronts meet the boundary
  bool square = false;   // square cells
  bool polar = false;    // graded square cells: polar rings
  bool quads = false;    // cells split into 2 x 2 quads
  int cells_per_turn = kPolarQuadSectors;  // of polar rings (polar_cells_per_turn)
  std::optional<PolarRowsPlan> rows;  // equilateral layers laid as polar rows
  // The control's law, continued from the outermost front's spacing (set by layered_law).
  std::optional<EdgeSizeLaw> beyond;

  double radius() const { return layers.radii.back(); }
  // The node spacing along an edge that carries the source, at arc length
  // d from it: the gap between the fronts inside R (half of it in a quad
  // face), `beyond` outside.
  double boundary_spacing(double d) const;
  // The size at distance d inside R (see the file comment).
  double size_inside(double d) const;
};

// @param[in] requested  the control's own law (VirtualGeometry::laws)
// @return the law; InvalidArgument or ResourceExhausted from the layers.
absl::StatusOr<LayeredLaw> layered_law(const LocalControl& control, const EdgeSizeLaw& requested,
                                       ElementType element);

class ChamberSizeField final : public SizeField3 {
 public:
  // @param[in] laws     the edge size law of each control (VirtualGeometry::laws)
  // @param[in] sources  the source position of each control (same order)
  // @return the field; nullptr when no control has layers (the request's own
  //         SourceSizeField is then the right one); InvalidArgument or
  //         ResourceExhausted from the layers or laws.
  static absl::StatusOr<std::unique_ptr<ChamberSizeField>> create(const SizingRequest& sizing,
                                                                  const std::vector<EdgeSizeLaw>& laws,
                                                                  const std::vector<Vec3>& sources);

  double size_at(const Vec3& p) const override;
  // As SourceSizeField::finest_refining_without, with the layered laws.
  double finest_refining_without(const Vec3& p, std::size_t control) const;
  // Beyond this distance from its source, control k's law is s_g.
  double reach(std::size_t k) const { return reach_.at(k); }

 private:
  ChamberSizeField() = default;
  double size_of(std::size_t k, const Vec3& p) const;  // control k's law alone (s_g beyond its reach)

  std::vector<EdgeSizeLaw> laws_;  // one per control (layered ones continued from their last spacing)
  std::vector<Vec3> sources_;
  std::vector<double> reach_;
  std::vector<const LayeredLaw*> layered_of_;  // per control, or nullptr
  std::vector<std::unique_ptr<LayeredLaw>> layered_;
  double global_size_ = 0;
};

}  // namespace bicameral
