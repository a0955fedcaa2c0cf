// File: front_bench.cpp
// The front mesher end to end on a square (mesh_planar_domain: CDT of the
// boundary, frontal point insertion, quality flips, smoothing): triangles
// per second at a uniform size, and with the smoothing off to isolate the
// insertion itself.
#include <benchmark/benchmark.h>

#include "core/front/mesh_planar_domain.h"
#include "tests/bench/bench_meshes.h"

namespace bicameral {
namespace {

void run(benchmark::State& state, int smoothing_passes) {
  const double side = static_cast<double>(state.range(0));  // in units of the element size
  const PlanarDomain domain = bench::square_domain(side, 1.0);
  const UniformSizeField2 size(1.0);
  FrontOptions options;
  options.smoothing_passes = smoothing_passes;
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto mesh = mesh_planar_domain(domain, size, options);
    if (!mesh.ok()) {
      state.SkipWithError(std::string(mesh.status().message()).c_str());
      return;
    }
    triangles = mesh->triangles.size();
    benchmark::DoNotOptimize(mesh->points.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(triangles) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_mesh_planar_domain(benchmark::State& state) { run(state, 3); }
void BM_mesh_planar_domain_no_smoothing(benchmark::State& state) { run(state, 0); }
BENCHMARK(BM_mesh_planar_domain)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mesh_planar_domain_no_smoothing)->Arg(50)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bicameral
