// File: write_obj.cpp
// See write_obj.h.
#include "core/io/write_obj.h"

#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

absl::Status write_obj(const std::vector<FaceMesh>& faces, std::ostream& stream) {
  TextOut out(stream);
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  out << "# bicameral surface mesh: " << g.points.size() << " nodes, " << faces.size() << " faces\n";
  for (const Vec3& p : g.points) out << "v " << Real{p.x()} << ' ' << Real{p.y()} << ' ' << Real{p.z()} << '\n';
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    out << "g face_" << m.face_id << "\n";
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << "f";
      for (int j = 0; j < k; ++j) out << " " << g.of_local[f][m.elements[e * k + j]] + 1;
      out << "\n";
    }
  }
  out.flush();
  if (!stream) return absl::DataLossError("writing the OBJ output failed");
  return absl::OkStatus();
}

absl::Status write_obj(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_obj(faces, out); });
}

}  // namespace bicameral
