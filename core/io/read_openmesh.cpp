// File: read_openmesh.cpp
// See read_openmesh.h. OpenMesh's IO header must come before its mesh types.
#include "core/io/read_openmesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <exception>
#include <numeric>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"

namespace bicameral {

namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
// A polygon mesh, so that quads arrive whole and are split by fan here,
// keeping one face id per input polygon.
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// Reads face_id whatever integer type the PLY declared it with.
template <typename T>
bool take_face_ids(PolyMesh& mesh, std::vector<int>* ids) {
  OpenMesh::FPropHandleT<T> h;
  if (!mesh.get_property_handle(h, "face_id")) return false;
  ids->clear();
  for (const auto f : mesh.faces()) ids->push_back(static_cast<int>(mesh.property(h, f)));
  return true;
}

bool read_face_ids(PolyMesh& mesh, std::vector<int>* ids) {
  return take_face_ids<int>(mesh, ids) || take_face_ids<unsigned int>(mesh, ids) ||
         take_face_ids<short>(mesh, ids) || take_face_ids<unsigned short>(mesh, ids) ||
         take_face_ids<signed char>(mesh, ids) || take_face_ids<unsigned char>(mesh, ids) ||
         take_face_ids<char>(mesh, ids);
}

// Vertex index -> index of the first vertex with exactly the same point.
std::vector<int> merge_exact_copies(const std::vector<Vec3>& points) {
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](int a, int b) {
    const Vec3& p = points[a];
    const Vec3& q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rep(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && points[order[k]] == points[order[k - 1]];
    rep[order[k]] = same ? rep[order[k - 1]] : order[k];
  }
  return rep;
}

Surface to_surface(const PolyMesh& mesh, const std::vector<int>& polygon_ids) {
  std::vector<Vec3> points;
  points.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    points.emplace_back(p[0], p[1], p[2]);
  }
  const std::vector<int> rep = merge_exact_copies(points);
  // Keep representatives in their original order.
  std::vector<int> new_index(points.size(), -1);
  Surface s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (rep[i] == static_cast<int>(i)) {
      new_index[i] = static_cast<int>(s.nodes.size());
      s.nodes.push_back(points[i]);
    }
  }
  std::vector<int> corners;
  for (const auto f : mesh.faces()) {
    corners.clear();
    for (const auto v : mesh.fv_range(f)) corners.push_back(new_index[rep[v.idx()]]);
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      s.triangles.push_back({corners[0], corners[k], corners[k + 1]});
      if (!polygon_ids.empty()) s.face_ids.push_back(polygon_ids[f.idx()]);
    }
  }
  return s;
}

}  // namespace

absl::StatusOr<Surface> read_with_openmesh(const OpenMeshInput& input) {
  const std::string format = input.extension.substr(1);
  PolyMesh mesh;
  OpenMesh::IO::Options options;
  if (input.binary_stl) options += OpenMesh::IO::Options::Binary;
  if (input.read_face_id) options += OpenMesh::IO::Options::Custom;
  bool ok = false;
  try {
    std::istringstream in{std::string(input.bytes)};
    ok = OpenMesh::IO::read_mesh(mesh, in, input.extension, options);
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("OpenMesh could not read the ", format, " input: ", e.what()));
  } catch (...) {
    return absl::InvalidArgumentError(absl::StrCat("OpenMesh could not read the ", format, " input"));
  }
  if (!ok) return absl::InvalidArgumentError(absl::StrCat("OpenMesh could not read the ", format, " input"));
  if (mesh.n_faces() == 0) return absl::InvalidArgumentError(absl::StrCat("the ", format, " input has no faces"));
  std::vector<int> polygon_ids;
  if (input.read_face_id && !read_face_ids(mesh, &polygon_ids)) {
    return absl::InvalidArgumentError("the PLY face property face_id could not be read");
  }
  return to_surface(mesh, polygon_ids);
}

}  // namespace bicameral
