// File: refine_shapes.cpp
// Circumcentre insertion for badly shaped triangles (see refine_shapes.h).
#include "core/geom/circumcenter.h"
#include "core/front/refine_shapes.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

inline int nxt(int i) { return i == 2 ? 0 : i + 1; }
inline int prv(int i) { return i == 0 ? 2 : i - 1; }

constexpr double kDegToRad = 0.017453292519943295;

// The vertex index of t's smallest angle (opposite its shortest edge).
int smallest_angle_vertex(const Triangulation& tri, int t) {
  double best = INFINITY;
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    const double l = (tri.point(tri.vertex(t, nxt(i))) - tri.point(tri.vertex(t, prv(i)))).squaredNorm();
    if (l < best) best = l, k = i;
  }
  return k;
}


class ShapeRefiner {
 public:
  ShapeRefiner(Triangulation& tri, std::vector<double>& vsize, const SizeField2& size, const ShapeOptions& opt)
      : tri_(tri), vsize_(vsize), size_(size), opt_(opt), limit_(std::sin(opt.min_angle_deg * kDegToRad)) {}

  absl::Status run(const CancelToken* cancel) {
    for (int t = 0; t < tri_.num_slots(); ++t) {
      if ((t & 16383) == 16383 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      consider(t);
    }
    const std::size_t bound = 4 * queue_.size() + 1024;
    for (std::size_t it = 0; it < queue_.size() && it < bound; ++it) {
      if ((it & 255) == 255 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      const auto [t, gen] = queue_[it];
      if (!tri_.alive(t) || tri_.generation(t) != gen) continue;
      absl::Status st = try_split(t);
      if (!st.ok()) return st;
    }
    return absl::OkStatus();
  }

 private:

  double sine(int t) const {
    return Triangulation::min_angle_sine(tri_.point(tri_.vertex(t, 0)), tri_.point(tri_.vertex(t, 1)),
                                         tri_.point(tri_.vertex(t, 2)));
  }

  void consider(int t) {
    if (!tri_.alive(t) || sine(t) >= limit_) return;
    // An angle between two boundary segments is the input's; leave it.
    const int k = smallest_angle_vertex(tri_, t);
    if (tri_.constrained(t, nxt(k)) && tri_.constrained(t, prv(k))) return;
    queue_.emplace_back(t, tri_.generation(t));
  }

  absl::Status try_split(int t) {
    const Vec2& a = tri_.point(tri_.vertex(t, 0));
    const Vec2& b = tri_.point(tri_.vertex(t, 1));
    const Vec2& c = tri_.point(tri_.vertex(t, 2));
    Vec2 cc;
    if (!circumcenter(a, b, c, &cc)) return absl::OkStatus();
    const double h = (vsize_[tri_.vertex(t, 0)] + vsize_[tri_.vertex(t, 1)] + vsize_[tri_.vertex(t, 2)]) / 3.0;
    if ((cc - a).norm() < opt_.min_radius_ratio * h) return absl::OkStatus();  // too small to split
    const Triangulation::Location loc = tri_.locate(cc, t, 4096);
    if (loc.kind != Triangulation::LocateKind::kInside) return absl::OkStatus();
    if (static_cast<std::size_t>(tri_.num_vertices()) >= opt_.max_vertices)
      return absl::ResourceExhaustedError(absl::StrCat("the mesh needs more than ", opt_.max_vertices, " points"));
    const double hc = size_.size_at(cc);
    if (!(hc > 0.0) || !std::isfinite(hc))
      return absl::InvalidArgumentError(absl::StrCat("the size field returned ", hc, " at (", cc.x(), ", ", cc.y(), ")"));
    // Every new triangle must beat the one being removed.
    const double need = std::min(limit_, sine(t) * 1.05);
    const int v = tri_.add_vertex(cc);
    if (!tri_.insert_vertex(v, loc.tri, need)) {
      tri_.pop_vertex();
      return absl::OkStatus();
    }
    vsize_.resize(tri_.num_vertices());
    vsize_[v] = hc;
    for (int n : tri_.created()) consider(n);
    return absl::OkStatus();
  }

  Triangulation& tri_;
  std::vector<double>& vsize_;
  const SizeField2& size_;
  const ShapeOptions& opt_;
  const double limit_;
  std::vector<std::pair<int, std::uint32_t>> queue_;
};

}  // namespace

absl::Status refine_shapes(Triangulation* tri, std::vector<double>* vertex_size, const SizeField2& size,
                           const ShapeOptions& options, const CancelToken* cancel) {
  vertex_size->resize(tri->num_vertices(), 0.0);
  ShapeRefiner refiner(*tri, *vertex_size, size, options);
  return refiner.run(cancel);
}

}  // namespace bicameral
