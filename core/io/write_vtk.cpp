// File: write_vtk.cpp
// See write_vtk.h. UNSTRUCTURED_GRID rather than POLYDATA (which a surface
// would need no cell types for): meshio, Python's usual mesh reader, reads
// only the former.
#include "core/io/write_vtk.h"

#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

absl::Status write_vtk(const std::vector<FaceMesh>& faces, std::ostream& stream) {
  TextOut out(stream);
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  std::size_t cells = 0, cell_ints = 0;
  for (const FaceMesh& m : faces) {
    cells += m.element_count();
    cell_ints += m.element_count() * (m.nodes_per_element() + 1);
  }
  out << "# vtk DataFile Version 3.0\nbicameral surface mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << g.points.size() << " double\n";
  for (const Vec3& p : g.points) out << Real{p.x()} << ' ' << Real{p.y()} << ' ' << Real{p.z()} << '\n';
  out << "CELLS " << cells << " " << cell_ints << "\n";
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << k;
      for (int j = 0; j < k; ++j) out << " " << g.of_local[f][m.elements[e * k + j]];
      out << "\n";
    }
  }
  out << "CELL_TYPES " << cells << "\n";
  for (const FaceMesh& m : faces) {
    for (std::size_t e = 0; e < m.element_count(); ++e) out << (m.nodes_per_element() == 4 ? 9 : 5) << "\n";
  }
  out << "CELL_DATA " << cells << "\nSCALARS face_id int 1\nLOOKUP_TABLE default\n";
  for (const FaceMesh& m : faces) {
    for (std::size_t e = 0; e < m.element_count(); ++e) out << m.face_id << "\n";
  }
  out << "SCALARS zone int 1\nLOOKUP_TABLE default\n";
  for (const FaceMesh& m : faces) {
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << (!m.zones.empty() && m.zones[e] == Zone::kChamber ? 1 : 0) << "\n";
    }
  }
  out.flush();
  if (!stream) return absl::DataLossError("writing the VTK output failed");
  return absl::OkStatus();
}

absl::Status write_vtk(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_vtk(faces, out); });
}

}  // namespace bicameral
