// File: polyline.h
// Arc-length parametrisation of a 3-D polyline (a tessellated CAD edge): the
// boundary stage places nodes on it by arc length, projects source points on
// it, and finds where a circle (sphere) of influence first meets it.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geom/vec.h"

namespace bicameral {

class Polyline3 {
 public:
  // Which way to walk along the polyline from a start arc length.
  enum class Walk { kForward, kBackward };

  // The closest point of the polyline to a query point.
  struct Projection {
    double s = 0.0;         // its arc length from the first point
    double distance = 0.0;  // its Euclidean distance to the query
    Vec3 point = Vec3::Zero();
  };

  // @param[in] points  #P >= 2 vertices in order; consecutive exact
  //                    duplicates are dropped; a closed curve repeats its
  //                    first point at the end.
  // @return InvalidArgument if a point is not finite or fewer than two
  //         distinct points remain (zero length).
  static absl::StatusOr<Polyline3> create(std::vector<Vec3> points);

  double length() const { return cumulative_.back(); }
  const std::vector<Vec3>& points() const { return points_; }
  // #P list: cumulative()[i] is the arc length of points()[i].
  const std::vector<double>& cumulative() const { return cumulative_; }

  // The point at arc length s; s is clamped to [0, length()].
  Vec3 point_at(double s) const;

  // The point at arc length s on the smooth curve the polyline samples: the
  // chord's point moved onto the circle through its segment and the next
  // vertex on either side (blended linearly along the segment, one circle
  // at an open end), so that a node between two input vertices of an arc
  // lies on the arc, not on the chord, and still equals point_at at every
  // vertex. Nearly straight runs and turns of over 90 degrees stay on the
  // chord. A closed curve wraps about its first point.
  Vec3 curve_point_at(double s) const;

  // The unit tangent at arc length s (of the segment holding s; at a vertex,
  // of the segment that starts there, or the last segment at the end).
  Vec3 tangent_at(double s) const;

  // The closest point of the polyline to p (the first one on a tie). Its s
  // is also the source's arc-length position: the plain arc length from a
  // source at p to another position s' is |s' − nearest(p).s|. O(#P).
  Projection nearest(const Vec3& p) const;

  // The arc length where the Euclidean distance from `source` first reaches
  // `radius`, walking from arc length 0 forward. std::nullopt if the whole
  // polyline stays closer than radius. If the start is already at distance
  // >= radius the answer is the start itself.
  // \pre radius >= 0 (a negative radius is treated as 0)
  std::optional<double> first_arc_at_distance(const Vec3& source, double radius) const;

  /// \overload walking from arc length `start` (clamped to [0, length()])
  /// in direction `walk`; used for sources inside an edge, once each way.
  std::optional<double> first_arc_at_distance(const Vec3& source, double radius, double start,
                                              Walk walk) const;

 private:
  Polyline3(std::vector<Vec3> points, std::vector<double> cumulative)
      : points_(std::move(points)), cumulative_(std::move(cumulative)) {}

  // Index i of the segment [points_[i], points_[i+1]] holding arc length s.
  int segment_of(double s) const;

  std::vector<Vec3> points_;
  std::vector<double> cumulative_;
};

}  // namespace bicameral
