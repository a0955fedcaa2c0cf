// libFuzzer: a face job's given boundary is untrusted input. The bytes edit
// the true boundary of a fixed two-face surface (nodes moved, arc lengths,
// sizes and ids changed, nodes dropped or repeated, virtual-vertex indices
// and the node count rewritten); prepare_surface must refuse the edit with a
// status or accept it, and an accepted boundary must mesh or fail with a
// status, never crash, hang or give an inverted element.
#include <cmath>
#include <limits>

#include "core/pipeline/mesh_group.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Two 8 x 8 squares folded at x = 8 (faces 1 and 2 share an edge), a corner
// control so the edges carry virtual vertices and graded sizes.
bicameral::Surface folded_plates() {
  bicameral::Surface s;
  s.nodes = {{0, 0, 0}, {8, 0, 0}, {8, 8, 0}, {0, 8, 0}, {8, 0, 8}, {8, 8, 8}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  s.face_ids = {1, 1, 2, 2};
  return s;
}

bicameral::SizingRequest sizing() {
  bicameral::SizingRequest r;
  r.global_size = 2;
  bicameral::LocalControl c;
  c.kind = bicameral::SourceKind::kFaceVertex;
  c.location = bicameral::Vec3(8, 0, 0);
  c.local_size = 0.5;
  c.radius = 2;
  r.local_controls.push_back(c);
  return r;
}

const bicameral::BoundaryDiscretization& true_boundary() {
  static const bicameral::BoundaryDiscretization boundary = [] {
    auto p = bicameral::prepare_surface(folded_plates(), sizing(), {}, bicameral::PipelineLimits{});
    if (!p.ok()) __builtin_trap();
    return (*p)->boundary;
  }();
  return boundary;
}

void edit(bicameral::fuzz::Bytes& in, bicameral::BoundaryDiscretization& b) {
  for (int k = 0; k < 8 && !in.empty(); ++k) {
    const std::uint8_t op = in.next();
    if (b.edges.empty()) return;
    auto& d = b.edges[in.next() % b.edges.size()];
    if (d.node_ids.empty()) continue;
    const std::size_t i = in.next() % d.node_ids.size();
    const double delta = (static_cast<int>(in.next()) - 128) * (op & 16 ? 1e-12 : 1e-2);
    switch (op % 9) {
      case 0: d.points[i][in.next() % 3] += delta; break;
      case 1: d.arc[i] += delta; break;
      case 2: d.target[i] = in.next() == 0 ? std::numeric_limits<double>::quiet_NaN() : d.target[i] * (1 + delta); break;
      case 3: d.node_ids[i] = d.node_ids[in.next() % d.node_ids.size()]; break;
      case 4:  // drop a node from every array
        d.node_ids.erase(d.node_ids.begin() + i), d.points.erase(d.points.begin() + i);
        d.arc.erase(d.arc.begin() + i), d.target.erase(d.target.begin() + i);
        break;
      case 5:  // repeat a node
        d.node_ids.insert(d.node_ids.begin() + i, d.node_ids[i]), d.points.insert(d.points.begin() + i, d.points[i]);
        d.arc.insert(d.arc.begin() + i, d.arc[i]), d.target.insert(d.target.begin() + i, d.target[i]);
        break;
      case 6:
        if (!d.virtual_vertex_nodes.empty()) d.virtual_vertex_nodes[0] = in.next();
        else d.virtual_vertex_nodes.push_back(in.next());
        break;
      case 7: b.node_count += static_cast<int>(in.next()) - 128; break;
      case 8: d.node_ids[i] += static_cast<int>(in.next()) - 128; break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::fuzz::Bytes in(data, size);
  bicameral::FaceJob job{{in.next() % 2 ? 1 : 2}, true_boundary()};
  if (in.next() % 2) job.face_ids.push_back(3 - job.face_ids[0]);
  edit(in, job.boundary);
  bicameral::PipelineLimits limits;
  limits.max_output_elements = 20000;
  auto prepared = bicameral::prepare_surface(folded_plates(), sizing(), {}, limits, nullptr, &job);
  if (!prepared.ok()) return 0;
  for (int g : (*prepared)->groups_to_mesh) {
    auto faces = bicameral::mesh_group(**prepared, g);
    if (bicameral::fuzz::inverted(faces)) __builtin_trap();
  }
  return 0;
}
