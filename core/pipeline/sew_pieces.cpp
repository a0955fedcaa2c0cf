// File: sew_pieces.cpp
#include "core/pipeline/sew_pieces.h"

#include <algorithm>

#include "absl/container/flat_hash_map.h"

namespace bicameral {

FaceMesh sew_meshes(const std::vector<FaceMesh>& pieces, int face_id) {
  FaceMesh out;
  out.face_id = face_id;
  if (!pieces.empty()) out.element_type = pieces.front().element_type;
  absl::flat_hash_map<std::int64_t, int> local;
  for (const FaceMesh& piece : pieces) {
    std::vector<int> index(piece.nodes.size());
    for (std::size_t i = 0; i < piece.nodes.size(); ++i) {
      auto [it, inserted] = local.try_emplace(piece.node_ids[i], static_cast<int>(out.nodes.size()));
      if (inserted) {
        out.node_ids.push_back(piece.node_ids[i]);
        out.nodes.push_back(piece.nodes[i]);
      }
      index[i] = it->second;
    }
    for (int v : piece.elements) out.elements.push_back(index[v]);
    out.zones.insert(out.zones.end(), piece.zones.begin(), piece.zones.end());
  }
  return out;
}

std::vector<FaceMesh> split_by_face(const FaceMesh& merged, const std::vector<int>& face_ids,
                                    const std::function<int(const Vec3&)>& face_of_point) {
  const int k = merged.nodes_per_element();
  std::vector<std::vector<std::size_t>> elements(face_ids.size());
  for (std::size_t e = 0; e < merged.element_count(); ++e) {
    Vec3 centroid = Vec3::Zero();
    for (int i = 0; i < k; ++i) centroid += merged.nodes[merged.elements[e * k + i]];
    const int id = face_of_point(centroid / k);
    const auto it = std::lower_bound(face_ids.begin(), face_ids.end(), id);
    if (it != face_ids.end() && *it == id) elements[it - face_ids.begin()].push_back(e);
  }
  std::vector<FaceMesh> out(face_ids.size());
  for (std::size_t f = 0; f < face_ids.size(); ++f) {
    FaceMesh& m = out[f];
    m.face_id = face_ids[f];
    m.element_type = merged.element_type;
    std::vector<int> used(merged.nodes.size(), -1);
    for (std::size_t e : elements[f])
      for (int i = 0; i < k; ++i) used[merged.elements[e * k + i]] = 0;
    for (std::size_t n = 0; n < used.size(); ++n) {
      if (used[n] < 0) continue;
      used[n] = static_cast<int>(m.nodes.size());
      m.node_ids.push_back(merged.node_ids[n]);
      m.nodes.push_back(merged.nodes[n]);
    }
    for (std::size_t e : elements[f]) {
      for (int i = 0; i < k; ++i) m.elements.push_back(used[merged.elements[e * k + i]]);
      m.zones.push_back(e < merged.zones.size() ? merged.zones[e] : Zone::kResidual);
    }
  }
  return out;
}

}  // namespace bicameral
