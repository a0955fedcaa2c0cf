// File: face_fingerprint.cpp
// See face_fingerprint.h.
#include "core/pipeline/face_fingerprint.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "core/sizing/chamber_size_field.h"

namespace bicameral {
namespace {

// FNV-1a over the bytes of plain values.
class Digest {
 public:
  template <typename T>
  void add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 1099511628211ull;
  }
  void add(const Vec3& p) { add(p.x()), add(p.y()), add(p.z()); }
  template <typename T>
  void add_all(const std::vector<T>& values) {
    add(values.size());
    for (const T& v : values) add(v);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

std::uint64_t global_digest(const PreparedSurface& p) {
  Digest d;
  const SizingRequest& s = p.sizing;
  d.add(s.global_size), d.add(static_cast<int>(s.element_type)), d.add(s.beta);
  // The geometric sizes are a function of these, the surface and the globals.
  d.add(s.curvature_segments), d.add(s.min_size);
  d.add(p.options.smoothing), d.add(p.options.feature_angle_deg);
  double largest = s.global_size;
  bool layered = false;
  for (const LocalControl& c : s.local_controls) {
    largest = std::max({largest, c.local_size, c.chamber_end_size});
    layered = layered || has_layers(c, s.element_type);
  }
  d.add(largest), d.add(layered);
  d.add_all(p.surface.nodes);
  d.add_all(p.surface.triangles);
  d.add_all(p.surface.face_ids);
  d.add_all(p.surface.corner_hints);
  d.add_all(p.topology.triangle_face);
  return d.value();
}

void add_control(const PreparedSurface& p, std::size_t k, Digest& d) {
  const LocalControl& c = p.sizing.local_controls[k];
  d.add(k), d.add(static_cast<int>(c.kind)), d.add(c.location), d.add(c.topology_ref), d.add(c.local_size);
  d.add(c.radius), d.add(static_cast<int>(c.shape)), d.add(c.direction), d.add(c.chamber_end_size);
  d.add(static_cast<int>(c.layer_function)), d.add(c.layer_count), d.add_all(c.layer_radii);
  d.add(static_cast<int>(c.transition)), d.add(static_cast<int>(c.stage_two));
  d.add(static_cast<int>(c.triangle_shape)), d.add(c.transition_layers);
  const VirtualGeometry& vg = p.virtual_geometry;
  const SourcePoint& src = vg.sources[k];
  d.add(static_cast<int>(src.kind)), d.add(src.position), d.add(src.vertex), d.add(src.edge), d.add(src.arc);
  d.add(src.face);
  if (k < vg.side_factors.size()) d.add(vg.side_factors[k]);
}

// Distance from p to the axis-aligned box [lo, hi] (0 inside).
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

}  // namespace

std::vector<std::uint64_t> face_fingerprints(const PreparedSurface& p) {
  const Topology& topo = p.topology;
  const VirtualGeometry& vg = p.virtual_geometry;
  const std::uint64_t global = global_digest(p);
  const std::size_t controls = std::min(p.sizing.local_controls.size(), vg.sources.size());
  // A layered chamber continues its law from its last front: its reach there
  // may pass the plain law's.
  std::vector<double> reach(controls);
  for (std::size_t k = 0; k < controls; ++k) {
    reach[k] = vg.laws[k].reaches_global_at();
    if (p.chamber_size_field) reach[k] = std::max(reach[k], p.chamber_size_field->reach(k));
  }
  std::vector<std::uint64_t> out;
  out.reserve(topo.faces.size());
  for (std::size_t f = 0; f < topo.faces.size(); ++f) {
    const TopoFace& face = topo.faces[f];
    Digest d;
    d.add(global), d.add(face.id);
    std::vector<int> edges;
    for (const FaceLoop& loop : face.loops)
      for (const EdgeUse& use : loop.uses) edges.push_back(use.edge);
    std::vector<char> on_edge(controls, 0);
    for (int e : edges) {
      const EdgeDiscretization& ed = p.boundary.edges[e];
      d.add(e), d.add(topo.edges[e].v0), d.add(topo.edges[e].v1);
      d.add_all(ed.points), d.add_all(ed.arc), d.add_all(ed.target), d.add_all(ed.virtual_vertex_nodes);
      if (static_cast<std::size_t>(e) < vg.edge_controls.size()) {
        d.add_all(vg.edge_controls[e]);
        for (int c : vg.edge_controls[e])
          if (static_cast<std::size_t>(c) < controls) on_edge[c] = 1;
      }
    }
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (int t : face.triangles)
      for (int n : p.surface.triangles[t]) lo = lo.cwiseMin(p.surface.nodes[n]), hi = hi.cwiseMax(p.surface.nodes[n]);
    for (std::size_t k = 0; k < controls; ++k) {
      const SourcePoint& src = vg.sources[k];
      const bool reaches = on_edge[k] || src.face == static_cast<int>(f) || !std::isfinite(reach[k]) ||
                           box_distance(src.position, lo, hi) < reach[k];
      if (!reaches) continue;
      add_control(p, k, d);
      for (int e : edges)
        if (k < vg.edge_end_distance.size() && static_cast<std::size_t>(e) < vg.edge_end_distance[k].size())
          d.add(vg.edge_end_distance[k][e]);
    }
    out.push_back(d.value());
  }
  return out;
}

std::vector<std::pair<int, std::uint64_t>> face_id_fingerprints(const PreparedSurface& p) {
  const std::vector<std::uint64_t> digests = face_fingerprints(p);
  std::vector<std::pair<int, std::uint64_t>> out;
  for (const auto& [id, g] : p.group_of_face_id) {
    const std::vector<int>& faces = p.topology.groups[g].faces;
    Digest d;
    for (int f : faces) d.add(digests[f]);
    out.emplace_back(id, faces.size() == 1 ? digests[faces[0]] : d.value());
  }
  return out;
}

}  // namespace bicameral
