// libFuzzer: the per-face pipeline on curved faces, where each chamber may
// be laid in a chart of its own (core/flatten/local_chart.h,
// core/chamber/chamber_chart.h). The bytes pick a surface built in code (a
// cylinder, a capped or split one, a spherical cap, a bumpy grid, a closed
// sphere or torus cut into pieces, a sheet with creases or a coarse fillet
// under one tag, optionally holed), its tessellation size, the element type and up to three controls
// placed at, on the edge through, or near input nodes. Any accepted input
// must mesh or fail with a status; a mesh must have no inverted element and
// only finite nodes.
#include <cmath>

#include "core/pipeline/mesh_group.h"
#include "tests/core/flatten/test_surfaces.h"
#include "tests/core/topology/test_sheets.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using bicameral::Surface;
using bicameral::Vec3;

// Each run must stay well inside the fuzzers' 30 s timeout under ASan + UBSan: about
// 1,000 input triangles and 4,000 output elements at most (an upper bound
// of every shape's area sets the edge and the global size).
constexpr double kInputTriangles = 1000, kOutputElements = 4000;
double area_bound(double r, double h) { return 2 * M_PI * r * std::max(r, h); }
double edge_for(double area, double count) { return std::sqrt(area / (0.433 * count)); }

Surface surface_from(bicameral::fuzz::Bytes& in, double* area) {
  const double r = 3.0 + in.next() % 28;  // 3 .. 30
  const double h = 2.0 + in.next() % 19;  // 2 .. 20
  *area = area_bound(r, h);
  const double edge = std::max(0.25 + 0.125 * (in.next() % 16), edge_for(*area, kInputTriangles));
  Surface s;
  switch (in.next() % 10) {
    case 0: s = bicameral::test::cylinder(r, h, edge); break;
    case 1: s = bicameral::test::cylinder(r, h, edge, 2 + in.next() % 3); break;
    case 2: s = bicameral::test::capped_cylinder(r, h, edge); break;
    case 3: s = bicameral::test::sphere_zone(r, 0.2 + 0.1 * (in.next() % 12), edge); break;
    case 4: s = bicameral::test::sphere_zone(r, 1.0 + 0.1 * (in.next() % 10), edge, 0.1 + 0.05 * (in.next() % 8)); break;
    case 5: s = bicameral::test::bumpy_grid(4 + in.next() % 20, 0.05 * (in.next() % 8), 0.5 * (in.next() % 12)); break;
    case 6: s = bicameral::test::sphere_zone(r, M_PI, edge); break;
    case 7: {
      const double b = std::max(1.0, r / (2 + in.next() % 4));
      *area = 4 * M_PI * M_PI * r * b;
      const double e = std::max(edge, edge_for(*area, kInputTriangles));
      s = bicameral::test::torus(r, b, bicameral::test::ring_count(2 * M_PI * r, e),
                                 bicameral::test::ring_count(2 * M_PI * b, e));
      break;
    }
    case 8:
      *area = 60 * 75;
      s = bicameral::test::bent_sheet(std::max(edge, edge_for(*area, kInputTriangles)));
      break;
    default:
      *area = 40 * 50;
      s = bicameral::test::coarse_fillet_sheet(1 + in.next() % 8, 2 + in.next() % 2,
                                               std::max(edge, edge_for(*area, kInputTriangles)));
      break;
  }
  if (in.next() % 4 == 0 && !s.nodes.empty()) {
    const Vec3 centre = s.nodes[in.next() % s.nodes.size()];
    s = bicameral::test::punch(s, centre, 0.5 + 0.5 * (in.next() % 8));
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::fuzz::Bytes in(data, size);
  double area = 0;
  Surface surface = surface_from(in, &area);
  if (surface.nodes.empty()) return 0;
  bicameral::SizingRequest sizing;
  sizing.global_size = std::max(0.5 + 0.5 * (in.next() % 12), edge_for(area, kOutputElements));
  sizing.element_type = in.next() % 3 == 0 ? bicameral::ElementType::kQuad : bicameral::ElementType::kTriangle;
  const int controls = in.next() % 4;
  for (int c = 0; c < controls; ++c) {
    bicameral::LocalControl lc;
    lc.kind = static_cast<bicameral::SourceKind>(in.next() % 3);
    const Vec3& node = surface.nodes[(in.next() | in.next() << 8) % surface.nodes.size()];
    lc.location = node + 0.05 * Vec3(in.next() % 3 - 1.0, in.next() % 3 - 1.0, in.next() % 3 - 1.0);
    lc.local_size = 0.1 + 0.1 * (in.next() % 16);
    lc.radius = lc.local_size * (1 + in.next() % 24);
    if (in.next() % 4 == 0) lc.layer_function = static_cast<bicameral::LayerFunction>(in.next() % 5);
    if (in.next() % 4 == 0) lc.chamber_end_size = lc.local_size * (1 + in.next() % 4);
    sizing.local_controls.push_back(lc);
  }
  bicameral::PipelineLimits limits;
  limits.max_output_elements = 2 * kOutputElements;  // chambers add theirs; more is refused before meshing
  auto prepared = bicameral::prepare_surface(std::move(surface), std::move(sizing), {}, limits);
  if (!prepared.ok()) return 0;
  for (int g : (*prepared)->groups_to_mesh) {
    auto faces = bicameral::mesh_group(**prepared, g);
    if (bicameral::fuzz::inverted(faces)) __builtin_trap();
    if (!faces.ok()) continue;
    for (const auto& face : *faces)
      for (const Vec3& p : face.mesh.nodes)
        if (!p.allFinite()) __builtin_trap();
  }
  return 0;
}
