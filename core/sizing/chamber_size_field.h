// File: chamber_size_field.h
// The size field seen around layered chambers. A face-interior chamber with
// a layer function (Fibonacci, ramp, ...) or an explicit layer count spaces
// its fronts by its layers, not by s_l: inside R its size is the spacing of
// its fronts at that radius (chamber_layers.h), and outside R the control's
// law (stage II, then H-shock growth, DESIGN.md §3) continues from the
// spacing of its outermost front instead of from s_l, so the residual
// grades away from the chamber's real edge length. Every other control
// keeps its law; the controls combine as in SourceSizeField (finest wins).
// A triangle chamber laid as polar rows (chamber_layers.h) has their
// spacing. In a quad face the sizes are the quads': R / N for even layers, and for
// graded layers (polar rings, chamber_layers.h) the geometric mean of a
// ring quad's radial and tangential side.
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
  // Beyond this distance from its source, control k's law is s_g.
  double reach(std::size_t k) const { return reach_.at(k); }

 private:
  struct Layered {
    Vec3 source;
    double radius = 0;
    ChamberLayers layers;  // sizes: the front spacing (triangles), the quad side (even quad layers)
    bool polar = false;    // a quad face's graded chamber: polar rings of kPolarQuadSectors cells
    std::optional<PolarRowsPlan> rows;  // a triangle chamber laid as polar rows
  };
  ChamberSizeField() = default;

  std::vector<EdgeSizeLaw> laws_;       // one per control (layered ones continued from their last spacing)
  std::vector<Vec3> sources_;
  std::vector<double> reach_;
  std::vector<const Layered*> layered_of_;  // per control, or nullptr
  std::vector<std::unique_ptr<Layered>> layered_;
  double global_size_ = 0;
};

// True when the control's chamber is spaced by layers rather than by s_l.
bool has_layers(const LocalControl& control);

}  // namespace bicameral
