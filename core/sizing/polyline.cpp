// File: polyline.cpp
// Arc-length queries on a 3-D polyline.
#include "core/sizing/polyline.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {
namespace {

// On the piece from `from` to `to` (|to − from| > 0), the first fraction
// τ in [0, 1] where |P(τ) − c| = radius, given |from − c| < radius. The
// squared distance a τ² + 2 b τ + k with k < 0 has exactly one positive root;
// the form is chosen to avoid cancellation.
std::optional<double> exit_fraction(const Vec3& from, const Vec3& to, const Vec3& c, double radius) {
  const Vec3 d = to - from;
  const Vec3 w = from - c;
  const double a = d.squaredNorm();
  const double b = d.dot(w);
  const double k = w.squaredNorm() - radius * radius;
  const double root = std::sqrt(std::max(0.0, b * b - a * k));
  const double tau = b > 0.0 ? -k / (b + root) : (root - b) / a;
  if (tau <= 1.0) return std::clamp(tau, 0.0, 1.0);
  return std::nullopt;
}

}  // namespace

absl::StatusOr<Polyline3> Polyline3::create(std::vector<Vec3> points) {
  std::vector<Vec3> kept;
  kept.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("Polyline3: point ", i, " is not finite"));
    }
    if (kept.empty() || points[i] != kept.back()) kept.push_back(points[i]);
  }
  if (kept.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("Polyline3: needs two distinct points, got ", points.size(), " points (", kept.size(),
                     " distinct)"));
  }
  std::vector<double> cumulative(kept.size(), 0.0);
  for (std::size_t i = 1; i < kept.size(); ++i) cumulative[i] = cumulative[i - 1] + (kept[i] - kept[i - 1]).norm();
  return Polyline3(std::move(kept), std::move(cumulative));
}

int Polyline3::segment_of(double s) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const int last_segment = static_cast<int>(points_.size()) - 2;
  return std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, last_segment);
}

Vec3 Polyline3::point_at(double s) const {
  if (!(s > 0.0)) return points_.front();
  if (s >= length()) return points_.back();
  const int i = segment_of(s);
  const double span = cumulative_[i + 1] - cumulative_[i];
  const double t = std::clamp((s - cumulative_[i]) / span, 0.0, 1.0);
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

namespace {

// The move that takes p, a point of the chord [a, b], onto the circle through
// a, b and c, the vertex after b; zero where the three points are nearly
// collinear or turn at b by 90 degrees or more.
Vec3 onto_circle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  if ((b - a).dot(c - b) <= 0.0) return Vec3::Zero();
  const Vec3 u = b - a, v = c - a;
  const Vec3 w = u.cross(v);
  const double w2 = w.squaredNorm();
  // sin^2 of the angle at a: under 1e-12 the sag is under 1e-6 of the chord
  // and the centre is ill-conditioned.
  if (!(w2 > 1e-12 * u.squaredNorm() * v.squaredNorm())) return Vec3::Zero();
  const Vec3 centre = a + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
  const Vec3 radial = p - centre;
  const double distance = radial.norm();
  if (!(distance > 0.0)) return Vec3::Zero();
  return centre + radial * ((a - centre).norm() / distance) - p;
}

}  // namespace

Vec3 Polyline3::curve_point_at(double s) const {
  const Vec3 p = point_at(s);
  const int last = static_cast<int>(points_.size()) - 1;  // segments
  if (last < 2 || !(s > 0.0) || s >= length()) return p;
  const int i = segment_of(s);
  const double span = cumulative_[i + 1] - cumulative_[i];
  const double t = std::clamp((s - cumulative_[i]) / span, 0.0, 1.0);
  const bool closed = points_.front() == points_.back();
  // The vertices before points_[i] and after points_[i + 1], if any.
  const int before = i > 0 ? i - 1 : (closed ? last - 1 : -1);
  const int after = i + 2 <= last ? i + 2 : (closed ? 1 : -1);
  const Vec3& a = points_[i];
  const Vec3& b = points_[i + 1];
  const Vec3 left = before >= 0 ? onto_circle(b, a, points_[before], p) : Vec3::Zero();
  const Vec3 right = after >= 0 ? onto_circle(a, b, points_[after], p) : Vec3::Zero();
  if (before < 0) return p + right;
  if (after < 0) return p + left;
  return p + (1.0 - t) * left + t * right;
}

Vec3 Polyline3::tangent_at(double s) const {
  const int i = segment_of(std::clamp(s, 0.0, length()));
  return (points_[i + 1] - points_[i]).normalized();
}

Polyline3::Projection Polyline3::nearest(const Vec3& p) const {
  Projection best;
  best.distance = (p - points_.front()).norm();
  best.point = points_.front();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec3 d = points_[i + 1] - points_[i];
    const double t = std::clamp((p - points_[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Vec3 q = points_[i] + t * d;
    const double dist = (p - q).norm();
    if (dist < best.distance) {
      best.distance = dist;
      best.point = q;
      best.s = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    }
  }
  return best;
}

std::optional<double> Polyline3::first_arc_at_distance(const Vec3& source, double radius) const {
  return first_arc_at_distance(source, radius, 0.0, Walk::kForward);
}

std::optional<double> Polyline3::first_arc_at_distance(const Vec3& source, double radius, double start,
                                                       Walk walk) const {
  radius = std::max(0.0, radius);
  start = std::clamp(std::isnan(start) ? 0.0 : start, 0.0, length());
  Vec3 from = point_at(start);
  if ((from - source).norm() >= radius) return start;
  const int first = segment_of(start);
  const int segments = static_cast<int>(points_.size()) - 1;
  if (walk == Walk::kForward) {
    double from_s = start;
    for (int i = first; i < segments; ++i) {  // at most #P − 1 pieces
      const Vec3& to = points_[i + 1];
      const double span = cumulative_[i + 1] - from_s;
      if (span > 0.0) {
        if (const auto tau = exit_fraction(from, to, source, radius)) return from_s + *tau * span;
      }
      from = to;
      from_s = cumulative_[i + 1];
    }
    return std::nullopt;
  }
  double from_s = start;
  // Walking backward, the piece of segment i runs from `from` down to points_[i].
  for (int i = (start > cumulative_[first] ? first : first - 1); i >= 0; --i) {
    const Vec3& to = points_[i];
    const double span = from_s - cumulative_[i];
    if (span > 0.0) {
      if (const auto tau = exit_fraction(from, to, source, radius)) return from_s - *tau * span;
    }
    from = to;
    from_s = cumulative_[i];
  }
  return std::nullopt;
}

}  // namespace bicameral
