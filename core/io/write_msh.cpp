// File: write_msh.cpp
// See write_msh.h. Gmsh's reader needs the entities before nodes that are
// classified on them, and counts that match the blocks exactly. Binary
// sections hold the same records as the ASCII ones, with ints as int32,
// counts and tags as size_t (8 bytes) and coordinates as doubles.
#include "core/io/write_msh.h"

#include <algorithm>
#include <cstdint>

#include "absl/strings/str_cat.h"
#include "core/io/file_bytes.h"
#include "core/io/global_nodes.h"
#include "core/io/text_out.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

// One record field after another: ASCII tokens separated by spaces, lines
// ended by end(); binary values back to back, end() writes nothing.
class MshSink {
 public:
  MshSink(std::ostream& out, bool binary) : out_(out), binary_(binary) {}

  MshSink& i32(int v) { return binary_ ? raw(static_cast<std::int32_t>(v)) : token(v); }
  MshSink& size(std::size_t v) { return binary_ ? raw(static_cast<std::uint64_t>(v)) : token(v); }
  MshSink& real(double v) { return binary_ ? raw(v) : token(Real{v}); }
  void end() {
    if (!binary_) out_ << '\n';
    first_ = true;
  }
  // Text that is ASCII in both encodings (section markers, data view headers).
  void text(const std::string& line) {
    out_ << line;
    first_ = true;
  }
  // A binary section's data ends with a newline before its end marker.
  void close_binary() {
    if (binary_) out_ << '\n';
  }
  void flush() { out_.flush(); }
  bool binary() const { return binary_; }
  // The text stream itself, for whole lines (after end()).
  TextOut& text() { return out_; }

 private:
  template <typename T>
  MshSink& raw(T v) {
    out_.bytes(&v, sizeof v);
    return *this;
  }
  template <typename T>
  MshSink& token(T v) {
    if (!first_) out_ << ' ';
    out_ << v;
    first_ = false;
    return *this;
  }

  TextOut out_;
  bool binary_;
  bool first_ = true;
};

void write_entities(const std::vector<FaceMesh>& faces, MshSink& out) {
  out.text("$Entities\n");
  out.size(0).size(0).size(faces.size()).size(0).end();
  for (const FaceMesh& m : faces) {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (!m.nodes.empty()) {
      lo = hi = m.nodes[0];
      for (const Vec3& p : m.nodes) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    out.i32(m.face_id).real(lo.x()).real(lo.y()).real(lo.z()).real(hi.x()).real(hi.y()).real(hi.z());
    out.size(0).size(0).end();  // no physical tags, no bounding curves
  }
  out.close_binary();
  out.text("$EndEntities\n");
}

// Node tag of global node position i: dense, 1-based.
std::size_t tag_of(int i) { return static_cast<std::size_t>(i) + 1; }

void write_nodes(const std::vector<FaceMesh>& faces, const GlobalNodes& g, MshSink& out,
                 const ParallelRunner& parallel) {
  std::vector<std::vector<int>> owned(faces.size());
  for (std::size_t i = 0; i < g.ids.size(); ++i) owned[g.owner_face[i]].push_back(static_cast<int>(i));
  out.text("$Nodes\n");
  out.size(faces.size()).size(g.ids.size()).size(g.ids.empty() ? 0 : 1).size(g.ids.size()).end();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<int>& nodes = owned[f];
    out.i32(2).i32(faces[f].face_id).i32(0).size(nodes.size()).end();
    if (out.binary()) {
      for (int i : nodes) out.size(tag_of(i)).end();
      for (int i : nodes) out.real(g.points[i].x()).real(g.points[i].y()).real(g.points[i].z()).end();
      continue;
    }
    // The same lines as the sink's tokens, formatted in blocks.
    write_text_blocks(out.text(), nodes.size(), parallel,
                      [&](TextBuffer& b, std::size_t k) { b << tag_of(nodes[k]) << '\n'; });
    write_text_blocks(out.text(), nodes.size(), parallel, [&](TextBuffer& b, std::size_t k) {
      const Vec3& p = g.points[static_cast<std::size_t>(nodes[k])];
      b << Real{p.x()} << ' ' << Real{p.y()} << ' ' << Real{p.z()} << '\n';
    });
  }
  out.close_binary();
  out.text("$EndNodes\n");
}

void write_elements(const std::vector<FaceMesh>& faces, const GlobalNodes& g, MshSink& out,
                    const ParallelRunner& parallel) {
  std::size_t total = 0;
  for (const FaceMesh& m : faces) total += m.element_count();
  out.text("$Elements\n");
  out.size(faces.size()).size(total).size(total == 0 ? 0 : 1).size(total).end();
  std::size_t tag = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const FaceMesh& m = faces[f];
    const int k = m.nodes_per_element();
    out.i32(2).i32(m.face_id).i32(k == 4 ? 3 : 2).size(m.element_count()).end();
    if (out.binary()) {
      for (std::size_t e = 0; e < m.element_count(); ++e) {
        out.size(++tag);
        for (int j = 0; j < k; ++j) out.size(tag_of(g.of_local[f][m.elements[e * k + j]]));
        out.end();
      }
      continue;
    }
    const std::size_t first_tag = tag + 1;
    write_text_blocks(out.text(), m.element_count(), parallel, [&](TextBuffer& b, std::size_t e) {
      b << first_tag + e;
      for (int j = 0; j < k; ++j) b << ' ' << tag_of(g.of_local[f][m.elements[e * k + j]]);
      b << '\n';
    });
    tag += m.element_count();
  }
  out.close_binary();
  out.text("$EndElements\n");
}

// A Gmsh post-processing view: string tag = its name, real tag = time,
// integer tags = time step, components, number of values (ASCII in both
// encodings); then per element its tag and value (binary: int32, double).
void write_zones(const std::vector<FaceMesh>& faces, MshSink& out, bool binary) {
  std::size_t total = 0;
  bool any_chamber = false;
  for (const FaceMesh& m : faces) {
    total += m.element_count();
    any_chamber = any_chamber || std::find(m.zones.begin(), m.zones.end(), Zone::kChamber) != m.zones.end();
  }
  if (!any_chamber) return;
  out.text(absl::StrCat("$ElementData\n1\n\"bicameral:zone\"\n1\n0\n3\n0\n1\n", total, "\n"));
  int tag = 0;
  for (const FaceMesh& m : faces) {
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      const bool chamber = !m.zones.empty() && m.zones[e] == Zone::kChamber;
      if (binary) {
        out.i32(++tag).real(chamber ? 1.0 : 0.0);
      } else {
        out.size(static_cast<std::size_t>(++tag)).i32(chamber ? 1 : 0).end();
      }
    }
  }
  out.close_binary();
  out.text("$EndElementData\n");
}

}  // namespace

absl::Status write_msh41(const std::vector<FaceMesh>& faces, std::ostream& out, const MshWriteOptions& options) {
  BICAMERAL_RETURN_IF_ERROR(check_unique_face_ids(faces));
  BICAMERAL_ASSIGN_OR_RETURN(const GlobalNodes g, collect_global_nodes(faces));
  MshSink sink(out, options.binary);
  if (options.binary) {
    sink.text("$MeshFormat\n4.1 1 8\n");
    sink.i32(1);
    sink.close_binary();
    sink.text("$EndMeshFormat\n");
  } else {
    sink.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  }
  write_entities(faces, sink);
  write_nodes(faces, g, sink, options.parallel);
  write_elements(faces, g, sink, options.parallel);
  write_zones(faces, sink, options.binary);
  sink.flush();
  if (!out) return absl::DataLossError("writing the MSH output failed");
  return absl::OkStatus();
}

absl::Status write_msh41(const std::vector<FaceMesh>& faces, const std::string& path, const MshWriteOptions& options) {
  return write_file_with(path, [&](std::ostream& out) { return write_msh41(faces, out, options); });
}

}  // namespace bicameral
