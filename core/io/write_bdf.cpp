// File: write_bdf.cpp
// See write_bdf.h. Free field keeps full precision where small field (8
// characters) would round coordinates to 5 or 6 digits; 16 characters per
// value is what the large-field and free-field readers all take.
#include "core/io/write_bdf.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

constexpr std::size_t kMaxId = 99'999'999;  // 8 digits

}  // namespace

std::string nastran_real(double v) {
  std::string s;
  for (int digits = 17; digits >= 1; --digits) {
    s = absl::StrFormat("%.*G", digits, v);
    // Nastran reads a value without a decimal point as an integer.
    if (s.find('.') == std::string::npos) {
      const std::size_t e = s.find('E');
      s.insert(e == std::string::npos ? s.size() : e, ".");
    }
    if (s.size() <= 16) break;
  }
  return s;
}

absl::Status write_bdf(const std::vector<FaceMesh>& faces, std::ostream& stream) {
  TextOut out(stream);
  BICAMERAL_RETURN_IF_ERROR(check_unique_face_ids(faces));
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  std::size_t elements = 0;
  for (const FaceMesh& m : faces) {
    elements += m.element_count();
    if (static_cast<std::size_t>(m.face_id) > kMaxId)
      return absl::FailedPreconditionError(absl::StrCat("face id ", m.face_id, " has more than 8 digits (Nastran PID)"));
  }
  if (g.points.size() > kMaxId || elements > kMaxId) {
    return absl::FailedPreconditionError(absl::StrCat("the mesh has ", g.points.size(), " nodes and ", elements,
                                                      " elements; Nastran ids have at most 8 digits"));
  }
  out << "$ bicameral surface mesh: " << g.points.size() << " nodes, " << elements << " shell elements, "
      << faces.size() << " faces\n";
  out << "$ PSHELL <face id> per face: material 1 and thickness 1. are placeholders (define MAT1 1)\n";
  out << "BEGIN BULK\n";
  for (std::size_t i = 0; i < g.points.size(); ++i) {
    const Vec3& p = g.points[i];
    out << "GRID," << i + 1 << ",," << nastran_real(p.x()) << "," << nastran_real(p.y()) << ","
        << nastran_real(p.z()) << "\n";
  }
  std::size_t tag = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      out << (k == 4 ? "CQUAD4," : "CTRIA3,") << ++tag << "," << m.face_id;
      for (int j = 0; j < k; ++j) out << "," << g.of_local[f][m.elements[e * k + j]] + 1;
      out << "\n";
    }
  }
  for (const FaceMesh& m : faces) out << "PSHELL," << m.face_id << ",1,1.,1,,1\n";
  out << "ENDDATA\n";
  out.flush();
  if (!stream) return absl::DataLossError("writing the BDF output failed");
  return absl::OkStatus();
}

absl::Status write_bdf(const std::vector<FaceMesh>& faces, const std::string& path) {
  return write_file_with(path, [&](std::ostream& out) { return write_bdf(faces, out); });
}

}  // namespace bicameral
