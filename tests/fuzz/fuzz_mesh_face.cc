// libFuzzer: the whole per-face pipeline (validate, topology, virtual
// geometry, discretization, chart, chambers, front mesher, quality) on
// small planar surfaces. Any accepted input must mesh or fail with a status;
// a returned mesh must have no inverted element.
#include "core/pipeline/mesh_face.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::fuzz::Bytes in(data, size);
  bicameral::Surface surface = bicameral::fuzz::surface_from(in, /*planar=*/true);
  bicameral::SizingRequest sizing = bicameral::fuzz::sizing_from(in);
  bicameral::PipelineLimits limits;
  limits.max_output_elements = 20000;  // keep each run short
  auto prepared = bicameral::prepare_surface(std::move(surface), std::move(sizing), {}, limits);
  if (!prepared.ok()) return 0;
  for (int f = 0; f < static_cast<int>((*prepared)->topology.faces.size()); ++f) {
    auto face = bicameral::mesh_face(**prepared, f);
    if (bicameral::fuzz::inverted(face)) __builtin_trap();
  }
  return 0;
}
