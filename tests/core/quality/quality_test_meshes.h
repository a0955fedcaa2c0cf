// Small meshes shared by the quality tests.
#pragma once

#include <functional>

#include "core/mesh/face_mesh.h"

namespace bicameral::testing {

// Structured triangle mesh on the grid x_i = xs(i), y_j = j (i in [i0, i1],
// j in [0, ny]); each cell split along its (i, j)–(i+1, j+1) diagonal, CCW
// seen from +z. Global node id = j·1000 + i, so two grids over adjacent
// column ranges share the ids on their common column. Cells whose column i
// satisfies chamber(i) are in a local chamber.
inline FaceMesh grid_triangles(int i0, int i1, int ny, const std::function<double(int)>& xs,
                               const std::function<bool(int)>& chamber) {
  FaceMesh m;
  const int nx = i1 - i0;
  auto local = [&](int i, int j) { return j * (nx + 1) + (i - i0); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = i0; i <= i1; ++i) {
      m.nodes.emplace_back(xs(i), j, 0.0);
      m.node_ids.push_back(j * 1000 + i);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = i0; i < i1; ++i) {
      const int a = local(i, j), b = local(i + 1, j), c = local(i + 1, j + 1), d = local(i, j + 1);
      m.elements.insert(m.elements.end(), {a, b, c, a, c, d});
      const Zone z = chamber(i) ? Zone::kChamber : Zone::kResidual;
      m.zones.insert(m.zones.end(), {z, z});
    }
  }
  return m;
}

inline double unit_spacing(int i) { return i; }
inline bool no_chamber(int) { return false; }
inline Vec3 up(const Vec3&) { return Vec3(0, 0, 1); }

}  // namespace bicameral::testing
