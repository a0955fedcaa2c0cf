// File: geometric_sizes.cpp
#include "core/sizing/geometric_sizes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "absl/strings/str_format.h"
#include "core/geom/closest_point_on_triangle.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

// Smallest curvature size over the faces at each node, each face on its own
// (a face boundary or a crease between faces is no curvature), from the
// normal cycle (Cohen-Steiner and Morvan): each triangle carries
// T_t = sum over its edges inside the face of beta_e |e| / 2 e e^T, beta_e
// the angle between the normals of the edge's two triangles; a node takes
// (sum T_t) / (sum area_t) over the triangles of its two rings, whose
// largest eigenvalue is the largest principal curvature there. Only
// triangle normals enter, so a node on a face boundary is not biased by a
// one-sided normal; the two rings keep a corner node's few triangles from
// deciding alone (on the sphere, tube and torus of the CAD corpus the
// estimate is within 0.97 - 1.28 of the exact curvature at every node).
absl::Status face_curvature_sizes(const Surface& s, const Topology& topo, int segments, std::vector<double>& h,
                                  const CancelToken* cancel) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> sides;  // edge -> its two triangles in the face
  std::unordered_map<int, std::vector<int>> node_triangles;      // node -> its triangles in the face
  std::unordered_map<int, Eigen::Matrix3d> tensor;
  std::unordered_map<int, double> area;
  std::vector<int> ring;
  const auto normal = [&](int t) {
    const auto& tri = s.triangles[t];
    return Vec3((s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]));
  };
  for (const TopoFace& face : topo.faces) {
    if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    sides.clear(), node_triangles.clear(), tensor.clear(), area.clear();
    for (int t : face.triangles) {
      const auto& tri = s.triangles[t];
      tensor[t] = Eigen::Matrix3d::Zero();
      area[t] = 0.5 * normal(t).norm();
      for (int k = 0; k < 3; ++k) {
        node_triangles[tri[k]].push_back(t);
        auto [it, inserted] = sides.try_emplace(edge_key(tri[k], tri[(k + 1) % 3]), std::array<int, 2>{t, -1});
        if (!inserted) it->second[1] = t;
      }
    }
    for (const auto& [key, tris] : sides) {
      if (tris[1] < 0) continue;
      const Vec3 n1 = normal(tris[0]), n2 = normal(tris[1]);
      const Vec3 e = s.nodes[key & 0xffffffffu] - s.nodes[key >> 32];
      const double len = e.norm();
      if (!(len > 0) || !(n1.norm() > 0) || !(n2.norm() > 0)) continue;
      const double beta = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
      const Eigen::Vector3d u = e / len;
      const Eigen::Matrix3d term = 0.5 * beta * len * (u * u.transpose());
      tensor[tris[0]] += term, tensor[tris[1]] += term;
    }
    for (const auto& [node, first] : node_triangles) {
      ring.clear();
      for (int t : first)
        for (int n : s.triangles[t]) {
          const auto& more = node_triangles[n];
          ring.insert(ring.end(), more.begin(), more.end());
        }
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      double total = 0;
      for (int t : ring) sum += tensor[t], total += area[t];
      if (!(total > 0)) continue;
      const double kappa = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sum / total, Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .maxCoeff();
      if (kappa > 0 && std::isfinite(kappa)) h[node] = std::min(h[node], curvature_size(1 / kappa, segments));
    }
  }
  return absl::OkStatus();
}

// Curvature sizes along every CAD edge: the circle through each node and its
// two neighbours (kappa = 2 sin(turn) / |next - previous|), kinks excluded.
void edge_curvature_sizes(const Surface& s, const Topology& topo, int segments, double feature_angle_deg,
                          std::vector<double>& h) {
  const double kink = feature_angle_deg * M_PI / 180;
  for (const TopoEdge& edge : topo.edges) {
    const int n = static_cast<int>(edge.nodes.size());
    if (n < 3) continue;
    // A closed edge repeats its first node at the end: its start is interior too.
    const int first = edge.closed() ? 0 : 1, last = edge.closed() ? n - 1 : n - 1;
    for (int k = first; k < last; ++k) {
      const Vec3& b = s.nodes[edge.nodes[k]];
      const Vec3& a = s.nodes[edge.nodes[k > 0 ? k - 1 : n - 2]];
      const Vec3& c = s.nodes[edge.nodes[k + 1]];
      const Vec3 d1 = b - a, d2 = c - b;
      if (!(d1.norm() > 0) || !(d2.norm() > 0) || !((c - a).norm() > 0)) continue;
      const double turn = std::atan2(d1.cross(d2).norm(), d1.dot(d2));
      if (turn > kink || !(turn > 0)) continue;
      const double kappa = 2 * std::sin(turn) / (c - a).norm();
      h[edge.nodes[k]] = std::min(h[edge.nodes[k]], curvature_size(1 / kappa, segments));
    }
  }
}

// One boundary segment of a face, with the direction into the face.
struct BoundarySegment {
  int a = -1, b = -1;
  Vec3 inward = Vec3::Zero();
};

// The face's boundary: the edges of its triangles that only one of them uses.
std::vector<BoundarySegment> face_boundary(const Surface& s, const TopoFace& face) {
  std::unordered_map<std::uint64_t, std::pair<int, int>> uses;  // key -> (count, triangle * 3 + corner)
  uses.reserve(3 * face.triangles.size());
  for (int t : face.triangles)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = uses.try_emplace(edge_key(s.triangles[t][k], s.triangles[t][(k + 1) % 3]), 0, 3 * t + k);
      ++it->second.first;
    }
  std::vector<BoundarySegment> out;
  for (const auto& [key, use] : uses) {
    if (use.first != 1) continue;
    const auto& tri = s.triangles[use.second / 3];
    const int k = use.second % 3;
    BoundarySegment seg{tri[k], tri[(k + 1) % 3], Vec3::Zero()};
    const Vec3 e = s.nodes[seg.b] - s.nodes[seg.a], w = s.nodes[tri[(k + 2) % 3]] - s.nodes[seg.a];
    const Vec3 in = w - (w.dot(e) / e.squaredNorm()) * e;
    if (!(in.norm() > 0) || !(e.norm() > 0)) continue;
    seg.inward = in.normalized();
    out.push_back(seg);
  }
  // Deterministic order whatever the hash map's.
  std::sort(out.begin(), out.end(), [](const BoundarySegment& x, const BoundarySegment& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

// A uniform grid of cells of side `cell` over segment bounding boxes. A
// segment far longer than the cell fills a million cells: the token is
// polled as cells fill, and status() is its status.
class SegmentGrid {
 public:
  SegmentGrid(const Surface& s, const std::vector<BoundarySegment>& segs, double cell, const CancelToken* cancel)
      : cell_(cell) {
    std::size_t filled = 0;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const Vec3 lo = s.nodes[segs[i].a].cwiseMin(s.nodes[segs[i].b]);
      const Vec3 hi = s.nodes[segs[i].a].cwiseMax(s.nodes[segs[i].b]);
      const auto c0 = key_of(lo), c1 = key_of(hi);
      for (long long x = c0[0]; x <= c1[0]; ++x)
        for (long long y = c0[1]; y <= c1[1]; ++y)
          for (long long z = c0[2]; z <= c1[2]; ++z) {
            if (cancel != nullptr && (++filled & 65535) == 0) {
              status_ = cancel->check();
              if (!status_.ok()) return;
            }
            cells_[pack({x, y, z})].push_back(static_cast<int>(i));
          }
    }
  }
  const absl::Status& status() const { return status_; }
  template <class Visit>
  void around(const Vec3& p, double radius, Visit&& visit) const {
    const auto c0 = key_of(p - Vec3::Constant(radius)), c1 = key_of(p + Vec3::Constant(radius));
    for (long long x = c0[0]; x <= c1[0]; ++x)
      for (long long y = c0[1]; y <= c1[1]; ++y)
        for (long long z = c0[2]; z <= c1[2]; ++z) {
          const auto it = cells_.find(pack({x, y, z}));
          if (it == cells_.end()) continue;
          for (int i : it->second) visit(i);
        }
  }

 private:
  std::array<long long, 3> key_of(const Vec3& p) const {
    return {static_cast<long long>(std::floor(p.x() / cell_)), static_cast<long long>(std::floor(p.y() / cell_)),
            static_cast<long long>(std::floor(p.z() / cell_))};
  }
  static std::uint64_t pack(const std::array<long long, 3>& k) {
    const auto m = [](long long v) { return static_cast<std::uint64_t>(v & 0x1fffff); };
    return m(k[0]) << 42 | m(k[1]) << 21 | m(k[2]);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  absl::Status status_;
};

// Where each boundary node of a face lies along its loop: the loop and the
// arc length from the loop's first node (-1 where the boundary is not a set
// of simple loops, which makes every distance along it infinite).
struct LoopPlace {
  std::unordered_map<int, std::pair<int, double>> at;  // node -> (loop, arc)
  std::vector<double> length;                          // per loop
  // The way along the loop from `offset_a` past node_a to `offset_b` past node_b.
  double along(int node_a, double offset_a, int node_b, double offset_b) const {
    const auto ia = at.find(node_a), ib = at.find(node_b);
    if (ia == at.end() || ib == at.end() || ia->second.first != ib->second.first) return kInfinite;
    const double L = length[ia->second.first];
    const double d = std::fmod(std::abs(ia->second.second + offset_a - (ib->second.second + offset_b)), L);
    return std::min(d, L - d);
  }
  static constexpr double kInfinite = 1e300;
};

LoopPlace loop_places(const Surface& s, const std::vector<BoundarySegment>& segs) {
  LoopPlace out;
  std::unordered_map<int, int> next;  // node -> the segment leaving it
  for (std::size_t i = 0; i < segs.size(); ++i)
    if (!next.emplace(segs[i].a, static_cast<int>(i)).second) return LoopPlace{};  // pinched: no places
  std::vector<char> used(segs.size(), 0);
  for (std::size_t first = 0; first < segs.size(); ++first) {
    if (used[first]) continue;
    const int loop = static_cast<int>(out.length.size());
    double arc = 0;
    int i = static_cast<int>(first);
    while (!used[i]) {
      used[i] = 1;
      out.at[segs[i].a] = {loop, arc};
      arc += (s.nodes[segs[i].b] - s.nodes[segs[i].a]).norm();
      const auto it = next.find(segs[i].b);
      if (it == next.end()) return LoopPlace{};  // an open chain: not a loop
      i = it->second;
    }
    out.length.push_back(arc);
  }
  return out;
}

// The width of each face at its boundary nodes, where it is below `cap`:
// the distance to the nearest point of the face's boundary that lies across
// the face (within 45 degrees of the node's inward normal) and is not just
// farther along the same boundary (the way along the loop at least twice
// the distance: a strip, the far side of a wedge sharper than about 50
// degrees; not the next nodes around a corner).
absl::Status proximity_sizes(const Surface& s, const Topology& topo, double cap, std::vector<double>& h,
                             const CancelToken* cancel) {
  const double cos_cone = std::cos(M_PI / 4);
  constexpr double kDetour = 2.0;
  for (const TopoFace& face : topo.faces) {
    if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    const std::vector<BoundarySegment> segs = face_boundary(s, face);
    if (segs.size() < 3) continue;
    const LoopPlace places = loop_places(s, segs);
    // Zero first: operator[] would value-initialize an Eigen vector, which
    // leaves it uninitialized (the sum then started from garbage, and the
    // corpus' 0.3 strip kept its width at one node of 32: 5.8 degree
    // triangles at s_g 4).
    std::unordered_map<int, Vec3> inward;
    for (const BoundarySegment& seg : segs)
      for (int node : {seg.a, seg.b}) inward.try_emplace(node, Vec3::Zero()).first->second += seg.inward;
    const SegmentGrid grid(s, segs, cap, cancel);
    BICAMERAL_RETURN_IF_ERROR(grid.status());
    std::vector<int> nodes;
    for (const auto& [node, dir] : inward) nodes.push_back(node);
    std::sort(nodes.begin(), nodes.end());
    // The width across from a point at `offset` past `node` along the
    // boundary, facing `inward_dir`: the segments at the node (skip < 0) or
    // the point's own segment `skip` are not across.
    const auto width = [&](const Vec3& p, const Vec3& inward_dir, int node, double offset, int skip) {
      const Vec3 n = inward_dir.normalized();
      double best = cap;
      if (!n.allFinite()) return best;
      grid.around(p, cap, [&](int i) {
        const BoundarySegment& seg = segs[i];
        if (skip >= 0 ? i == skip : seg.a == node || seg.b == node) return;
        const Vec3 a = s.nodes[seg.a], b = s.nodes[seg.b];
        const Vec3 e = b - a;
        const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
        const Vec3 d = a + t * e - p;
        const double dist = d.norm();
        if (!(dist < best) || !(dist > 0) || d.dot(n) < cos_cone * dist) return;
        if (places.along(node, offset, seg.a, t * e.norm()) < kDetour * dist) return;
        best = dist;
      });
      return best;
    };
    std::unordered_map<int, double> own;  // what each node sees itself
    for (int node : nodes) {
      const double w = width(s.nodes[node], inward[node], node, 0.0, -1);
      own[node] = w;
      h[node] = std::min(h[node], w);
    }
    // A node that sees nothing across (a strip's end corner, which sees the
    // far side only around the corner, within the detour) takes what the
    // segments beside it see from their midpoints, facing the far side
    // squarely. Nodes that see a width keep theirs (a long segment's
    // midpoint is nearer a wedge's tip than its far end), and so do corners
    // under 60 degrees (a wedge's tip, whose width goes to 0: its sides are
    // graded towards it by sharp_corners instead, down to the tip's own
    // element). The sum of two unit inward normals is at least 1 long
    // exactly at corners of 60 degrees and more.
    const auto takes_midpoints = [&](int node) { return own.at(node) >= cap && inward.at(node).norm() >= 1.0; };
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const BoundarySegment& seg = segs[i];
      if (!takes_midpoints(seg.a) && !takes_midpoints(seg.b)) continue;
      const Vec3 mid = 0.5 * (s.nodes[seg.a] + s.nodes[seg.b]);
      const double half = 0.5 * (s.nodes[seg.b] - s.nodes[seg.a]).norm();
      const double w = width(mid, seg.inward, seg.a, half, static_cast<int>(i));
      for (int node : {seg.a, seg.b})
        if (takes_midpoints(node)) h[node] = std::min(h[node], w);
    }
  }
  return absl::OkStatus();
}

// h_j <= h_i + g |p_i - p_j| over the edges of the tessellation, from the
// finest node outwards (each node settles once).
absl::Status grade(const Surface& s, double g, std::vector<double>& h, const CancelToken* cancel) {
  const int nn = static_cast<int>(s.nodes.size());
  std::vector<int> start(nn + 1, 0), adj;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1], ++start[t[(k + 1) % 3] + 1];
  for (int i = 0; i < nn; ++i) start[i + 1] += start[i];
  adj.resize(start[nn]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      adj[fill[a]++] = b, adj[fill[b]++] = a;
    }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int i = 0; i < nn; ++i) queue.push({h[i], i});
  std::vector<char> done(nn, 0);
  std::size_t pops = 0;
  while (!queue.empty()) {
    const auto [hi, i] = queue.top();
    queue.pop();
    if (done[i] || hi > h[i]) continue;
    done[i] = 1;
    if (cancel && (++pops & 8191) == 0) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    for (int k = start[i]; k < start[i + 1]; ++k) {
      const int j = adj[k];
      const double candidate = hi + g * (s.nodes[i] - s.nodes[j]).norm();
      if (candidate < h[j]) h[j] = candidate, queue.push({candidate, j});
    }
  }
  return absl::OkStatus();
}

// The convex corners of each face under kSharpCornerDeg: the face's angle at
// a loop's vertex is the sum of its triangles' angles there. Vertices on a
// seam (a cut through a closed face) are no corners.
absl::StatusOr<std::vector<SharpCorner>> sharp_corners(const Surface& s, const Topology& topo,
                                                       const std::vector<double>& h, double ln_beta, double floor,
                                                       const CancelToken* cancel) {
  std::vector<SharpCorner> out;
  const double limit = kSharpCornerDeg * M_PI / 180.0;
  for (std::size_t f = 0; f < topo.faces.size(); ++f) {
    if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    const TopoFace& face = topo.faces[f];
    std::unordered_map<int, double> angle;  // vertex node -> the face's angle there
    for (const FaceLoop& loop : face.loops)
      for (std::size_t i = 0; i < loop.uses.size(); ++i) {
        const EdgeUse& in = loop.uses[i];
        const EdgeUse& next = loop.uses[(i + 1) % loop.uses.size()];
        const TopoEdge& edge = topo.edges[in.edge];
        if (edge.seam || topo.edges[next.edge].seam) continue;
        angle.emplace(in.forward ? edge.nodes.back() : edge.nodes.front(), 0.0);
      }
    if (angle.empty()) continue;
    for (int t : face.triangles) {
      const auto& tri = s.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const auto it = angle.find(tri[k]);
        if (it == angle.end()) continue;
        const Vec3 u = s.nodes[tri[(k + 1) % 3]] - s.nodes[tri[k]], v = s.nodes[tri[(k + 2) % 3]] - s.nodes[tri[k]];
        it->second += std::atan2(u.cross(v).norm(), u.dot(v));
      }
    }
    for (const auto& [node, a] : angle) {
      if (!(a > 0) || a >= limit) continue;
      SharpCorner c;
      c.node = node;
      c.face = static_cast<int>(f);
      c.angle = a;
      c.slope = std::min(2 * std::sin(a / 2), ln_beta);
      c.tip_size = std::max(h[node], floor);
      out.push_back(c);
    }
  }
  // The maps' order is not the input's: sort, so the output does not depend on it.
  std::sort(out.begin(), out.end(),
            [](const SharpCorner& a, const SharpCorner& b) { return std::tie(a.face, a.node) < std::tie(b.face, b.node); });
  return out;
}

}  // namespace

absl::StatusOr<GeometricSizes> geometric_sizes(const Surface& surface, const Topology& topology,
                                               const GeometricSizeOptions& options, const CancelToken* cancel) {
  const double sg = options.global_size;
  if (!(sg > 0) || !std::isfinite(sg) || !(options.beta > 1) || options.min_size < 0 || options.min_size > sg ||
      (options.curvature_segments != 0 && options.curvature_segments < 3))
    return absl::InvalidArgumentError(absl::StrFormat(
        "geometric sizes: global size %g, beta %g, min size %g, curvature segments %d out of range", sg,
        options.beta, options.min_size, options.curvature_segments));
  GeometricSizes out;
  out.node_size.assign(surface.nodes.size(), sg);
  std::vector<double>& h = out.node_size;
  if (options.curvature_segments > 0) {
    BICAMERAL_RETURN_IF_ERROR(face_curvature_sizes(surface, topology, options.curvature_segments, h, cancel));
    edge_curvature_sizes(surface, topology, options.curvature_segments, options.feature_angle_deg, h);
  }
  BICAMERAL_RETURN_IF_ERROR(proximity_sizes(surface, topology, sg, h, cancel));
  const double floor = options.min_size > 0 ? options.min_size : sg / 1000;
  for (double& x : h) x = std::clamp(x, floor, sg);
  BICAMERAL_RETURN_IF_ERROR(grade(surface, std::log(options.beta), h, cancel));
  for (double& x : h) {
    x = std::min(x, sg);
    out.active = out.active || x < sg;
  }
  BICAMERAL_ASSIGN_OR_RETURN(out.corners, sharp_corners(surface, topology, h, std::log(options.beta), floor, cancel));
  out.active = out.active || !out.corners.empty();
  return out;
}

double corner_size_at(const std::vector<SharpCorner>& corners, const Surface& surface, const Vec3& p) {
  double h = std::numeric_limits<double>::infinity();
  for (const SharpCorner& c : corners) h = std::min(h, c.size_at((p - surface.nodes[c.node]).norm()));
  return h;
}

std::vector<SharpCorner> face_corners(const std::vector<SharpCorner>& corners, int face) {
  const auto by_face = [](const SharpCorner& c, int f) { return c.face < f; };
  const auto first = std::lower_bound(corners.begin(), corners.end(), face, by_face);
  const auto last = std::lower_bound(first, corners.end(), face + 1, by_face);
  return std::vector<SharpCorner>(first, last);
}

}  // namespace bicameral
