// File: uv_locator.h
// Point location in a flattening: which chart triangle holds a chart point,
// and where in it. A uniform grid of buckets over the chart (about one cell
// per triangle) holds each triangle in the cells its bounding box meets; a
// query tests the triangles of its own cell. A point outside every triangle
// (a boundary chord that bulges past a concave stretch of the chart
// boundary, or a hole's chord) goes to the nearest triangle, searched ring
// by ring: it then maps to the surface's boundary, never off the surface.
#pragma once

#include <array>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

class UvLocator {
 public:
  struct Location {
    int triangle = -1;                 // index into triangles(); -1 only when there are none
    Vec3 barycentric = Vec3(1, 0, 0);  // each >= 0, sum 1
    bool inside = false;               // q lies in the triangle (up to rounding)
  };

  // @param[in] uv         #P chart positions
  // @param[in] triangles  #T counter-clockwise node triples into uv
  UvLocator(std::vector<Vec2> uv, std::vector<std::array<int, 3>> triangles);

  Location locate(const Vec2& q) const;

  const std::vector<Vec2>& uv() const { return uv_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

 private:
  int ix(double x) const;
  int iy(double y) const;
  // The nearest triangle to q by rings of cells around q's cell.
  Location nearest(const Vec2& q) const;

  std::vector<Vec2> uv_;
  std::vector<std::array<int, 3>> triangles_;
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;  // CSR: cell c holds items_[start_[c] .. start_[c + 1])
  std::vector<int> items_;
};

}  // namespace bicameral
