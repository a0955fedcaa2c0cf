// File: quality_bench.cpp
// measure_quality (DESIGN.md §7: per-element metrics, percentiles, unique
// edges and size conformity, neighbour size ratio) on 10^6 triangles.
#include <benchmark/benchmark.h>

#include "core/quality/measure_quality.h"
#include "tests/bench/bench_meshes.h"

namespace bicameral {
namespace {

void BM_measure_quality(benchmark::State& state) {
  const FaceMesh mesh = bench::grid_face(static_cast<int>(state.range(0)));  // 2·n² triangles
  for (auto _ : state) {
    QualityStats q = measure_quality(
        mesh, [](const Vec3&) { return 1.2; }, [](const Vec3&) { return Vec3(0, 0, 1); });
    benchmark::DoNotOptimize(q.elements);
  }
  state.counters["triangles"] = static_cast<double>(mesh.element_count());
  state.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(mesh.element_count()) * state.iterations(), benchmark::Counter::kIsRate);
}
// 708² · 2 = 1,002,528 triangles.
BENCHMARK(BM_measure_quality)->Arg(100)->Arg(708)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bicameral
