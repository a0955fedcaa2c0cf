// File: write_vtu.cpp
// See write_vtu.h. The angle is spelled out in scalar arithmetic, in a
// fixed order, so that the Python package's writer (client/python) gives
// the same bits for the same mesh.
#include "core/io/write_vtu.h"

#include <algorithm>
#include <cmath>

#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

double corner_angle_deg(const Vec3& prev, const Vec3& at, const Vec3& next) {
  const double ax = prev.x() - at.x(), ay = prev.y() - at.y(), az = prev.z() - at.z();
  const double bx = next.x() - at.x(), by = next.y() - at.y(), bz = next.z() - at.z();
  const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  const double sine = std::sqrt(cx * cx + cy * cy + cz * cz);
  const double cosine = ax * bx + ay * by + az * bz;
  return std::atan2(sine, cosine) * (180.0 / M_PI);
}

void open_array(TextOut& out, const char* type, const char* name, int components) {
  out << "        <DataArray type=\"" << type << "\"";
  if (name[0] != '\0') out << " Name=\"" << name << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n";
}

void close_array(TextOut& out) { out << "        </DataArray>\n"; }

}  // namespace

absl::Status write_vtu(const std::vector<FaceMesh>& faces, std::ostream& stream) {
  TextOut out(stream);
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  std::size_t cells = 0;
  for (const FaceMesh& m : faces) cells += m.element_count();
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n";
  out << "    <Piece NumberOfPoints=\"" << g.points.size() << "\" NumberOfCells=\"" << cells << "\">\n";
  out << "      <Points>\n";
  open_array(out, "Float64", "", 3);
  for (const Vec3& p : g.points) out << Real{p.x()} << ' ' << Real{p.y()} << ' ' << Real{p.z()} << '\n';
  close_array(out);
  out << "      </Points>\n      <Cells>\n";
  open_array(out, "Int64", "connectivity", 1);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      for (int j = 0; j < k; ++j) out << (j == 0 ? "" : " ") << g.of_local[f][m.elements[e * k + j]];
      out << "\n";
    }
  }
  close_array(out);
  open_array(out, "Int64", "offsets", 1);
  std::size_t offset = 0;
  for (const FaceMesh& m : faces)
    for (std::size_t e = 0; e < m.element_count(); ++e) out << (offset += m.nodes_per_element()) << "\n";
  close_array(out);
  open_array(out, "UInt8", "types", 1);
  for (const FaceMesh& m : faces)
    for (std::size_t e = 0; e < m.element_count(); ++e) out << (m.nodes_per_element() == 4 ? 9 : 5) << "\n";
  close_array(out);
  out << "      </Cells>\n      <CellData Scalars=\"face_id\">\n";
  open_array(out, "Int32", "face_id", 1);
  for (const FaceMesh& m : faces)
    for (std::size_t e = 0; e < m.element_count(); ++e) out << m.face_id << "\n";
  close_array(out);
  open_array(out, "UInt8", "zone", 1);
  for (const FaceMesh& m : faces)
    for (std::size_t e = 0; e < m.element_count(); ++e)
      out << (!m.zones.empty() && m.zones[e] == Zone::kChamber ? 1 : 0) << "\n";
  close_array(out);
  open_array(out, "Float64", "min_angle", 1);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      double smallest = 180.0;
      for (int j = 0; j < k; ++j) {
        const Vec3& prev = g.points[g.of_local[f][m.elements[e * k + (j + k - 1) % k]]];
        const Vec3& at = g.points[g.of_local[f][m.elements[e * k + j]]];
        const Vec3& next = g.points[g.of_local[f][m.elements[e * k + (j + 1) % k]]];
        smallest = std::min(smallest, corner_angle_deg(prev, at, next));
      }
      out << Real{smallest, 9} << '\n';
    }
  }
  close_array(out);
  out << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.flush();
  if (!stream) return absl::DataLossError("writing the VTU output failed");
  return absl::OkStatus();
}

absl::Status write_vtu(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_vtu(faces, out); });
}

}  // namespace bicameral
