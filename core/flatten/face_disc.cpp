// File: face_disc.cpp
// Renumbering, half-edge pairing by sorting (no hash map in the hot path),
// boundary loops, the Euler-characteristic check, then the virtual fans.
#include "core/flatten/face_disc.h"

#include <algorithm>
#include <numeric>
#include <tuple>

#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

struct HalfEdge {
  int lo, hi;    // node pair, lo < hi
  int triangle;  // local triangle
  bool forward;  // runs lo -> hi in its triangle
};

absl::Status face_error(int face_id, const std::string& what) {
  return absl::FailedPreconditionError(absl::StrFormat("face %d cannot be flattened: %s", face_id, what));
}

// Local node numbering: the face's surface nodes, sorted.
void renumber(const Surface& surface, const TopoFace& face, FaceDisc& disc) {
  std::vector<int>& nodes = disc.surface_nodes;
  nodes.reserve(3 * face.triangles.size());
  for (int t : face.triangles)
    for (int n : surface.triangles[t]) nodes.push_back(n);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  disc.real_nodes = nodes.size();
  disc.points.reserve(nodes.size());
  for (int n : nodes) disc.points.push_back(surface.nodes[n]);
  disc.triangles.reserve(face.triangles.size());
  for (int t : face.triangles) {
    std::array<int, 3> local;
    for (int k = 0; k < 3; ++k)
      local[k] = static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), surface.triangles[t][k]) - nodes.begin());
    disc.triangles.push_back(local);
  }
  disc.real_triangles = disc.triangles.size();
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];  // path halving
  return x;
}

// Pairs half-edges: fills `next_boundary` (the head of the boundary half-edge
// leaving each node, -1 if none), counts edges and triangle components.
struct Pairing {
  std::vector<int> next_boundary;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  int components = 0;
};

absl::StatusOr<Pairing> pair_half_edges(const FaceDisc& disc) {
  std::vector<HalfEdge> half;
  half.reserve(3 * disc.triangles.size());
  for (std::size_t t = 0; t < disc.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = disc.triangles[t][k], b = disc.triangles[t][(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), a < b});
    }
  std::sort(half.begin(), half.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle); });
  Pairing out;
  out.next_boundary.assign(disc.real_nodes, -1);
  std::vector<int> parent(disc.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0, j = 0; i < half.size(); i = j) {
    for (j = i; j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi;) ++j;
    ++out.edges;
    const HalfEdge& h = half[i];
    if (j - i > 2) return face_error(disc.face_id, absl::StrFormat("edge %d-%d is used by %d triangles", disc.surface_nodes[h.lo], disc.surface_nodes[h.hi], j - i));
    if (j - i == 2) {
      if (half[i].forward == half[i + 1].forward)
        return face_error(disc.face_id, absl::StrFormat("edge %d-%d is used twice in one direction", disc.surface_nodes[h.lo], disc.surface_nodes[h.hi]));
      parent[find_root(parent, half[i].triangle)] = find_root(parent, half[i + 1].triangle);
      continue;
    }
    const int from = h.forward ? h.lo : h.hi, to = h.forward ? h.hi : h.lo;
    if (out.next_boundary[from] != -1)
      return face_error(disc.face_id, absl::StrFormat("the boundary pinches at node %d", disc.surface_nodes[from]));
    out.next_boundary[from] = to;
    ++out.boundary_edges;
  }
  for (std::size_t t = 0; t < parent.size(); ++t) out.components += find_root(parent, static_cast<int>(t)) == static_cast<int>(t);
  return out;
}

// Walks the boundary half-edges into loops (each step consumes one edge, so
// the walk is bounded by the boundary edge count).
std::vector<std::vector<int>> boundary_loops(std::vector<int> next, std::size_t boundary_edges) {
  std::vector<std::vector<int>> loops;
  std::size_t steps = 0;
  for (std::size_t start = 0; start < next.size(); ++start) {
    if (next[start] < 0) continue;
    std::vector<int> loop;
    int v = static_cast<int>(start);
    while (next[v] >= 0 && steps <= boundary_edges) {
      loop.push_back(v);
      const int w = next[v];
      next[v] = -1;
      v = w;
      ++steps;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

double loop_length(const FaceDisc& disc, const std::vector<int>& loop) {
  double length = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    length += (disc.points[loop[(i + 1) % loop.size()]] - disc.points[loop[i]]).norm();
  return length;
}

// One virtual centre per hole, at the length-weighted centroid of its loop,
// and a fan of triangles that closes it, oriented like the face: the face
// runs a -> b along the loop, so the fan triangle runs b -> a.
void fill_holes(FaceDisc& disc) {
  for (const auto& hole : disc.holes) {
    Vec3 centroid = Vec3::Zero();
    double total = 0;
    for (std::size_t i = 0; i < hole.size(); ++i) {
      const Vec3 &a = disc.points[hole[i]], &b = disc.points[hole[(i + 1) % hole.size()]];
      const double l = (b - a).norm();
      centroid += 0.5 * l * (a + b);
      total += l;
    }
    const int centre = static_cast<int>(disc.points.size());
    disc.points.push_back(centroid / total);
    for (std::size_t i = 0; i < hole.size(); ++i) disc.triangles.push_back({hole[(i + 1) % hole.size()], hole[i], centre});
  }
}

}  // namespace

absl::StatusOr<FaceDisc> make_face_disc(const Surface& surface, const TopoFace& face) {
  FaceDisc disc;
  disc.face_id = face.id;
  if (face.triangles.empty()) return face_error(face.id, "it has no triangles");
  renumber(surface, face, disc);
  auto pairing = pair_half_edges(disc);
  if (!pairing.ok()) return pairing.status();
  if (pairing->components != 1)
    return face_error(face.id, absl::StrFormat("its triangles form %d separate pieces", pairing->components));
  std::vector<std::vector<int>> loops = boundary_loops(std::move(pairing->next_boundary), pairing->boundary_edges);
  if (loops.empty())
    return face_error(face.id, "it is closed (no boundary loop, sphere-like); split it into two or more faces");
  // Euler: V - E + F = 2 - 2g - b for a connected orientable surface.
  const long long chi = static_cast<long long>(disc.real_nodes) - static_cast<long long>(pairing->edges) +
                        static_cast<long long>(disc.real_triangles);
  const long long twice_genus = 2 - static_cast<long long>(loops.size()) - chi;
  if (twice_genus != 0)
    return face_error(face.id, absl::StrFormat("it has genus %g (Euler characteristic %d with %d boundary loops); "
                                               "cut it into faces without handles",
                                               0.5 * static_cast<double>(twice_genus), chi, loops.size()));
  std::size_t outer = 0;
  double longest = -1;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const double l = loop_length(disc, loops[i]);
    if (l > longest) longest = l, outer = i;
  }
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (i == outer) disc.outer_loop = std::move(loops[i]);
    else disc.holes.push_back(std::move(loops[i]));
  }
  fill_holes(disc);
  return disc;
}

}  // namespace bicameral
