// File: delaunay_flips.cpp
#include "core/front/delaunay_flips.h"

#include <algorithm>
#include <cstdint>

#include "core/front/triangulation.h"
#include "core/geom/edge_key.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

absl::Status flip_to_delaunay(TriMesh2& mesh, const std::vector<bool>& fixed, const CancelToken* cancel) {
  Triangulation tri;
  for (const Vec2& p : mesh.points) tri.add_vertex(p);
  for (const auto& t : mesh.triangles) tri.add_triangle(t[0], t[1], t[2]);
  // Neighbours from the edges, matched by sorting (edge i of t is opposite
  // its vertex i).
  struct Half {
    std::uint64_t key;
    int t, i;
  };
  std::vector<Half> half;
  half.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      half.push_back({undirected_edge_key(mesh.triangles[t][(i + 1) % 3], mesh.triangles[t][(i + 2) % 3]),
                      static_cast<int>(t), i});
  std::sort(half.begin(), half.end(), [](const Half& a, const Half& b) {
    return a.key != b.key ? a.key < b.key : a.t < b.t;
  });
  for (std::size_t k = 0; k < half.size();) {
    std::size_t j = k + 1;
    while (j < half.size() && half[j].key == half[k].key) ++j;
    if (j - k == 2) {
      tri.set_neighbor(half[k].t, half[k].i, half[k + 1].t);
      tri.set_neighbor(half[k + 1].t, half[k + 1].i, half[k].t);
      const int a = static_cast<int>(half[k].key >> 32), b = static_cast<int>(half[k].key & 0xffffffffu);
      if (fixed[a] && fixed[b]) tri.set_constrained(half[k].t, half[k].i, true);
    }
    k = j;
  }
  BICAMERAL_RETURN_IF_ERROR(tri.make_delaunay(cancel));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) mesh.triangles[t][i] = tri.vertex(static_cast<int>(t), i);
  return absl::OkStatus();
}

}  // namespace bicameral
