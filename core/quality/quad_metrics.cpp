// File: quad_metrics.cpp
// Per-quad shape measures (see quad_metrics.h).
#include "core/quality/quad_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bicameral {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kResolution = 8.0 * std::numeric_limits<double>::epsilon();

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Unsigned angle between two vectors in degrees, [0, 180]; atan2 keeps it
// accurate near 0 and 180 where acos is not. 0 if either vector is zero.
double angle_deg(const Vec3& u, const Vec3& v) { return std::atan2(u.cross(v).norm(), u.dot(v)) * kRadToDeg; }

void set_degenerate(QuadMetrics& m) {
  m.degenerate = true;
  m.inverted = false;
  m.scaled_jacobian = 0.0;
  m.min_angle_deg = 0.0;
  m.max_angle_deg = 360.0;
  m.skew_deg = 90.0;
  m.warp_deg = 180.0;
}

// Warp of one diagonal split: the quad is cut along P[i]–P[i+2].
double split_warp_deg(const std::array<Vec3, 4>& p, int i) {
  const Vec3& o = p[i];
  const Vec3 n1 = (p[(i + 1) % 4] - o).cross(p[(i + 2) % 4] - o);
  const Vec3 n2 = (p[(i + 2) % 4] - o).cross(p[(i + 3) % 4] - o);
  return angle_deg(n1, n2);
}

}  // namespace

QuadMetrics quad_metrics(const std::array<Vec3, 4>& p, const Vec3& reference_normal) {
  QuadMetrics m;
  const Vec3 vector_area = 0.5 * (p[2] - p[0]).cross(p[3] - p[1]);
  m.area = vector_area.norm();
  const double d_max = std::max((p[2] - p[0]).norm(), (p[3] - p[1]).norm());
  double l_max = 0.0, l_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double l = (p[(i + 1) % 4] - p[i]).norm();
    l_max = std::max(l_max, l);
    l_min = std::min(l_min, l);
  }
  const bool all_finite = finite(p[0]) && finite(p[1]) && finite(p[2]) && finite(p[3]);
  if (!all_finite || !(2.0 * m.area > kResolution * d_max * d_max) || !(l_min > kResolution * l_max)) {
    set_degenerate(m);
    return m;
  }
  // Signs come from the reference normal; without a usable one, from the
  // quad's own normal (then nothing is inverted, reflex corners still show).
  const bool has_reference = finite(reference_normal) && reference_normal.squaredNorm() > 0.0;
  const Vec3 up = has_reference ? reference_normal : vector_area;
  m.inverted = has_reference && vector_area.dot(reference_normal) < 0.0;

  m.scaled_jacobian = std::numeric_limits<double>::infinity();
  m.min_angle_deg = std::numeric_limits<double>::infinity();
  m.max_angle_deg = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Vec3 e1 = p[(i + 1) % 4] - p[i];
    const Vec3 e2 = p[(i + 3) % 4] - p[i];
    const Vec3 cross = e1.cross(e2);
    const bool reflex = cross.dot(up) < 0.0;
    const double sine = cross.norm() / (e1.norm() * e2.norm());
    const double angle = std::atan2(cross.norm(), e1.dot(e2)) * kRadToDeg;
    m.scaled_jacobian = std::min(m.scaled_jacobian, reflex ? -sine : sine);
    const double interior = reflex ? 360.0 - angle : angle;
    m.min_angle_deg = std::min(m.min_angle_deg, interior);
    m.max_angle_deg = std::max(m.max_angle_deg, interior);
  }

  // Mid-lines: midpoint of edge 30 → midpoint of edge 12, and midpoint of
  // edge 01 → midpoint of edge 23 (the factor ½ does not change the angle).
  const Vec3 mid_a = (p[1] + p[2]) - (p[3] + p[0]);
  const Vec3 mid_b = (p[2] + p[3]) - (p[0] + p[1]);
  m.skew_deg = std::abs(90.0 - angle_deg(mid_a, mid_b));
  m.warp_deg = std::max(split_warp_deg(p, 0), split_warp_deg(p, 1));
  return m;
}

double quad_scaled_jacobian2(const std::array<Vec2, 4>& q) {
  // Each side once (the smoother's inner loop): corner k sees side k leaving
  // and side k - 1 arriving.
  std::array<Vec2, 4> e;
  std::array<double, 4> l;
  for (int k = 0; k < 4; ++k) {
    e[k] = q[(k + 1) % 4] - q[k];
    l[k] = e[k].norm();
    if (!(l[k] > 0.0)) return -1.0;
  }
  double w = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& prev = e[(k + 3) % 4];
    w = std::min(w, (prev.x() * e[k].y() - prev.y() * e[k].x()) / (l[k] * l[(k + 3) % 4]));
  }
  return w;
}

double quad_aspect2(const std::array<Vec2, 4>& q) {
  const double a = (q[1] + q[2] - q[0] - q[3]).norm(), b = (q[2] + q[3] - q[0] - q[1]).norm();
  if (!(std::min(a, b) > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(a, b) / std::min(a, b);
}

}  // namespace bicameral
