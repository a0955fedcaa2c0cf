// File: triangle_metrics.cpp
// Per-triangle shape measures (see triangle_metrics.h).
#include "core/quality/triangle_metrics.h"

#include <cmath>
#include <limits>

namespace bicameral {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// See TriangleMetrics::degenerate for why 8·ε.
constexpr double kCrossResolution = 8.0 * std::numeric_limits<double>::epsilon();

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

TriangleMetrics triangle_metrics(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& reference_normal) {
  TriangleMetrics m;
  // Edge i is opposite corner i.
  const Vec3 e[3] = {c - b, a - c, b - a};
  const double len[3] = {e[0].norm(), e[1].norm(), e[2].norm()};
  const Vec3 normal = e[2].cross(-e[1]);  // AB × AC
  const double twice_area = normal.norm();
  m.area = 0.5 * twice_area;

  int shortest = 0, longest = 0;
  for (int i = 1; i < 3; ++i) {
    if (len[i] < len[shortest]) shortest = i;
    if (len[i] > len[longest]) longest = i;
  }
  const double l_max = len[longest];
  if (!finite(a) || !finite(b) || !finite(c) || !(twice_area > kCrossResolution * l_max * l_max)) {
    m.degenerate = true;
    m.min_angle_deg = 0.0;
    m.max_angle_deg = 180.0;
    m.gamma = 0.0;
    m.aspect_ratio = std::numeric_limits<double>::infinity();
    return m;
  }
  if (finite(reference_normal)) m.inverted = normal.dot(reference_normal) < 0.0;

  // The smallest angle faces the shortest edge, the largest the longest one.
  // atan2(|u×v|, u·v) stays accurate near 0° and 180°, where acos does not;
  // |u×v| is twice the area at every corner.
  auto corner_angle = [&](int i) {
    // The edges leaving corner i are e[i+2] and -e[i+1] (e.g. at A: B−A and
    // C−A), so their dot product is −e[i+1]·e[i+2].
    const double dot = -e[(i + 1) % 3].dot(e[(i + 2) % 3]);
    return std::atan2(twice_area, dot) * kRadToDeg;
  };
  m.min_angle_deg = corner_angle(shortest);
  m.max_angle_deg = corner_angle(longest);

  const double perimeter = len[0] + len[1] + len[2];
  m.gamma = 4.0 * twice_area * twice_area / (perimeter * len[0] * len[1] * len[2]);
  m.aspect_ratio = std::sqrt(3.0) * l_max * l_max / (2.0 * twice_area);
  return m;
}

}  // namespace bicameral
