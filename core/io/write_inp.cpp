// File: write_inp.cpp
// See write_inp.h. A face's boundary nodes are found from its own elements
// (the ends of edges that only one element uses), so holes count too and
// no topology is needed.
#include "core/io/write_inp.h"

#include <algorithm>
#include <unordered_map>

#include "core/geom/edge_key.h"
#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

// Abaqus reads at most 16 entries on a data line.
void write_id_lines(const std::vector<std::size_t>& ids, TextOut& out) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out << ids[i];
    out << ((i % 16 == 15 || i + 1 == ids.size()) ? ",\n" : ", ");
  }
}

// Dense numbers (1-based) of the nodes on the face's boundary, ascending.
std::vector<std::size_t> boundary_nodes(const FaceMesh& m, const std::vector<int>& global_of_local) {
  const int k = m.nodes_per_element();
  std::unordered_map<std::uint64_t, int> uses;
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int j = 0; j < k; ++j) ++uses[undirected_edge_key(m.elements[e * k + j], m.elements[e * k + (j + 1) % k])];
  std::vector<std::size_t> out;
  for (const auto& [key, count] : uses) {
    if (count != 1) continue;
    for (const std::uint32_t local : {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)})
      out.push_back(static_cast<std::size_t>(global_of_local[local]) + 1);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

absl::Status write_inp(const std::vector<FaceMesh>& faces, std::ostream& stream) {
  TextOut out(stream);
  BICAMERAL_RETURN_IF_ERROR(check_unique_face_ids(faces));
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  std::size_t elements = 0;
  for (const FaceMesh& m : faces) elements += m.element_count();
  out << "** bicameral surface mesh: " << g.points.size() << " nodes, " << elements << " shell elements, "
      << faces.size() << " faces\n";
  out << "** Sets: NALL, EALL, FACE<id> (elements), CHAMBER / RESIDUAL (zones), FACE<id>_BOUNDARY (nodes)\n";
  out << "*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < g.points.size(); ++i) {
    const Vec3& p = g.points[i];
    out << i + 1 << ", " << Real{p.x()} << ", " << Real{p.y()} << ", " << Real{p.z()} << '\n';
  }
  std::vector<std::size_t> chamber, residual;
  std::size_t tag = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    out << "*ELEMENT, TYPE=" << (k == 4 ? "S4" : "S3") << ", ELSET=FACE" << m.face_id << "\n";
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << ++tag;
      for (int j = 0; j < k; ++j) out << ", " << g.of_local[f][m.elements[e * k + j]] + 1;
      out << "\n";
      (!m.zones.empty() && m.zones[e] == Zone::kChamber ? chamber : residual).push_back(tag);
    }
  }
  if (elements > 0) out << "*ELSET, ELSET=EALL, GENERATE\n1, " << elements << ", 1\n";
  if (!chamber.empty()) {
    out << "*ELSET, ELSET=CHAMBER\n";
    write_id_lines(chamber, out);
  }
  if (!residual.empty()) {
    out << "*ELSET, ELSET=RESIDUAL\n";
    write_id_lines(residual, out);
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<std::size_t> nodes = boundary_nodes(faces[f], g.of_local[f]);
    if (nodes.empty()) continue;
    out << "*NSET, NSET=FACE" << faces[f].face_id << "_BOUNDARY\n";
    write_id_lines(nodes, out);
  }
  out.flush();
  if (!stream) return absl::DataLossError("writing the INP output failed");
  return absl::OkStatus();
}

absl::Status write_inp(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_inp(faces, out); });
}

}  // namespace bicameral
