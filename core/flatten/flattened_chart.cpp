// File: flattened_chart.cpp
#include "core/flatten/flattened_chart.h"

#include <cmath>

#include "core/flatten/smooth_surface.h"

namespace bicameral {
namespace {

std::vector<std::array<int, 3>> real_triangles(const Flattening& f) {
  return {f.disc.triangles.begin(), f.disc.triangles.begin() + static_cast<std::ptrdiff_t>(f.disc.real_triangles)};
}

// Ring-averaged stretch per real node: sqrt(Σ area3 / Σ area2) over the
// node's triangles, so that neighbouring nodes see nearly the same value
// and the size field stays continuous.
std::vector<double> node_stretch(const Flattening& f) {
  const FaceDisc& d = f.disc;
  std::vector<double> area3(d.real_nodes, 0.0), area2(d.real_nodes, 0.0);
  for (std::size_t t = 0; t < d.real_triangles; ++t) {
    const auto& tri = d.triangles[t];
    const double a3 = (d.points[tri[1]] - d.points[tri[0]]).cross(d.points[tri[2]] - d.points[tri[0]]).norm();
    const Vec2 e1 = f.uv[tri[1]] - f.uv[tri[0]], e2 = f.uv[tri[2]] - f.uv[tri[0]];
    const double a2 = e1.x() * e2.y() - e1.y() * e2.x();
    for (int n : tri) area3[n] += a3, area2[n] += a2;
  }
  std::vector<double> s(d.real_nodes, 1.0);
  for (std::size_t n = 0; n < d.real_nodes; ++n)
    if (area2[n] > 0 && area3[n] > 0) s[n] = std::sqrt(area3[n] / area2[n]);
  return s;
}

}  // namespace

FlattenedChart::FlattenedChart(const Flattening& f)
    : surface_({f.disc.points.begin(), f.disc.points.begin() + static_cast<std::ptrdiff_t>(f.disc.real_nodes)},
               real_triangles(f)),
      chart_({f.uv.begin(), f.uv.begin() + static_cast<std::ptrdiff_t>(f.disc.real_nodes)}, real_triangles(f)),
      node_stretch_(node_stretch(f)),
      method_(f.method) {
  normals_.reserve(f.disc.real_triangles);
  const auto& p = surface_.points();
  for (const auto& t : surface_.triangles())
    normals_.push_back((p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).normalized());
  node_normals_ = corner_normals(p, surface_.triangles());
}

Vec2 FlattenedChart::to_2d(const Vec3& p) const {
  const TriangleGrid3::Hit hit = surface_.nearest(p);
  if (hit.triangle < 0) return Vec2::Zero();
  const auto& t = chart_.triangles()[hit.triangle];
  const Vec3& w = hit.closest.barycentric;
  return w[0] * chart_.uv()[t[0]] + w[1] * chart_.uv()[t[1]] + w[2] * chart_.uv()[t[2]];
}

Vec3 FlattenedChart::to_3d(const Vec2& q) const {
  const UvLocator::Location at = chart_.locate(q);
  if (at.triangle < 0) return Vec3::Zero();
  const auto& t = surface_.triangles()[at.triangle];
  const Vec3& w = at.barycentric;
  return w[0] * surface_.points()[t[0]] + w[1] * surface_.points()[t[1]] + w[2] * surface_.points()[t[2]];
}

Vec3 FlattenedChart::to_surface(const Vec2& q) const {
  const UvLocator::Location at = chart_.locate(q);
  if (at.triangle < 0) return Vec3::Zero();
  return smooth_point(surface_.points(), node_normals_, surface_.triangles()[at.triangle], at.barycentric);
}

Vec3 FlattenedChart::normal_at(const Vec3& p) const {
  const TriangleGrid3::Hit hit = surface_.nearest(p);
  return hit.triangle < 0 ? Vec3::UnitZ() : normals_[hit.triangle];
}

double FlattenedChart::stretch_at(const Vec2& q) const {
  const UvLocator::Location at = chart_.locate(q);
  if (at.triangle < 0) return 1.0;
  const auto& t = chart_.triangles()[at.triangle];
  const Vec3& w = at.barycentric;
  return w[0] * node_stretch_[t[0]] + w[1] * node_stretch_[t[1]] + w[2] * node_stretch_[t[2]];
}

}  // namespace bicameral
