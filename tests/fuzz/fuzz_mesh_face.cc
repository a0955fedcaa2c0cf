// libFuzzer: the whole per-face pipeline (validate, topology, virtual
// geometry, discretization, chart, chambers, front mesher, quality) on
// small planar surfaces, sometimes with narrow faces merged. Any accepted
// input must mesh or fail with a status; a returned mesh must have no
// inverted element.
#include "core/pipeline/mesh_group.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::fuzz::Bytes in(data, size);
  bicameral::Surface surface = bicameral::fuzz::surface_from(in, /*planar=*/true);
  bicameral::SizingRequest sizing = bicameral::fuzz::sizing_from(in);
  if (in.next() % 4 == 0) sizing.small_feature_tolerance = 0.5 * (in.next() % 8);
  bicameral::PipelineLimits limits;
  limits.max_output_elements = 20000;  // keep each run short
  auto prepared = bicameral::prepare_surface(std::move(surface), std::move(sizing), {}, limits);
  if (!prepared.ok()) return 0;
  for (int g : (*prepared)->groups_to_mesh) {
    auto faces = bicameral::mesh_group(**prepared, g);
    if (bicameral::fuzz::inverted(faces)) __builtin_trap();
  }
  return 0;
}
