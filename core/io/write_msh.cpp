// File: write_msh.cpp
// See write_msh.h. Gmsh's reader needs the entities before nodes that are
// classified on them, and counts that match the blocks exactly.
#include "core/io/write_msh.h"

#include <algorithm>
#include <limits>
#include <unordered_set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

absl::Status check_face_ids(const std::vector<FaceMesh>& faces) {
  std::unordered_set<int> seen;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].face_id < 1) {
      return absl::InvalidArgumentError(absl::StrCat("faces[", f, "].face_id = ", faces[f].face_id, " is below 1"));
    }
    if (!seen.insert(faces[f].face_id).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("faces[", f, "].face_id = ", faces[f].face_id, " is used by an earlier face"));
    }
  }
  return absl::OkStatus();
}

void write_entities(const std::vector<FaceMesh>& faces, std::ostream& out) {
  out << "$Entities\n0 0 " << faces.size() << " 0\n";
  for (const FaceMesh& m : faces) {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (!m.nodes.empty()) {
      lo = hi = m.nodes[0];
      for (const Vec3& p : m.nodes) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    out << absl::StrFormat("%d %.17g %.17g %.17g %.17g %.17g %.17g 0 0\n", m.face_id, lo.x(), lo.y(), lo.z(),
                           hi.x(), hi.y(), hi.z());
  }
  out << "$EndEntities\n";
}

void write_nodes(const std::vector<FaceMesh>& faces, const GlobalNodes& g, std::ostream& out) {
  std::vector<std::vector<int>> owned(faces.size());
  for (std::size_t i = 0; i < g.ids.size(); ++i) owned[g.owner_face[i]].push_back(static_cast<int>(i));
  std::int64_t min_tag = 0, max_tag = 0;
  if (!g.ids.empty()) {
    min_tag = *std::min_element(g.ids.begin(), g.ids.end()) + 1;
    max_tag = *std::max_element(g.ids.begin(), g.ids.end()) + 1;
  }
  out << "$Nodes\n" << faces.size() << " " << g.ids.size() << " " << min_tag << " " << max_tag << "\n";
  for (std::size_t f = 0; f < faces.size(); ++f) {
    out << "2 " << faces[f].face_id << " 0 " << owned[f].size() << "\n";
    for (int i : owned[f]) out << g.ids[i] + 1 << "\n";
    for (int i : owned[f]) {
      out << absl::StrFormat("%.17g %.17g %.17g\n", g.points[i].x(), g.points[i].y(), g.points[i].z());
    }
  }
  out << "$EndNodes\n";
}

void write_elements(const std::vector<FaceMesh>& faces, const GlobalNodes& g, std::ostream& out) {
  std::size_t total = 0;
  for (const FaceMesh& m : faces) total += m.element_count();
  out << "$Elements\n" << faces.size() << " " << total << " " << (total == 0 ? 0 : 1) << " " << total << "\n";
  std::size_t tag = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    out << "2 " << m.face_id << " " << (k == 4 ? 3 : 2) << " " << m.element_count() << "\n";
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << ++tag;
      for (int j = 0; j < k; ++j) out << " " << g.ids[g.of_local[f][m.elements[e * k + j]]] + 1;
      out << "\n";
    }
  }
  out << "$EndElements\n";
}

// A Gmsh post-processing view: string tag = its name, real tag = time,
// integer tags = time step, components, number of values.
void write_zones(const std::vector<FaceMesh>& faces, std::ostream& out) {
  std::size_t total = 0;
  bool any_chamber = false;
  for (const FaceMesh& m : faces) {
    total += m.element_count();
    any_chamber = any_chamber || std::find(m.zones.begin(), m.zones.end(), Zone::kChamber) != m.zones.end();
  }
  if (!any_chamber) return;
  out << "$ElementData\n1\n\"bicameral:zone\"\n1\n0\n3\n0\n1\n" << total << "\n";
  std::size_t tag = 0;
  for (const FaceMesh& m : faces) {
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      const bool chamber = !m.zones.empty() && m.zones[e] == Zone::kChamber;
      out << ++tag << " " << (chamber ? 1 : 0) << "\n";
    }
  }
  out << "$EndElementData\n";
}

}  // namespace

absl::Status write_msh41(const std::vector<FaceMesh>& faces, std::ostream& out) {
  BICAMERAL_RETURN_IF_ERROR(check_face_ids(faces));
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_entities(faces, out);
  write_nodes(faces, g, out);
  write_elements(faces, g, out);
  write_zones(faces, out);
  if (!out) return absl::DataLossError("writing the MSH output failed");
  return absl::OkStatus();
}

absl::Status write_msh41(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_msh41(faces, out); });
}

}  // namespace bicameral
