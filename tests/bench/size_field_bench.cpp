// File: size_field_bench.cpp
// SourceSizeField::size_at, the query the front mesher and the quality stage
// make for every candidate point and every edge: the large case of
// compare_gmsh.py (plate 1000 x 1000, s_g 4, controls s_l 0.25, R 6 on a
// grid), with 1, 20 and 200 controls.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/sizing/source_size_field.h"

namespace bicameral {
namespace {

SourceSizeField grid_field(int controls) {
  EdgeSizeLawParams params;
  params.local_size = 0.25;
  params.radius = 6;
  params.global_size = 4;
  params.beta = 1.4;
  const EdgeSizeLaw law = *EdgeSizeLaw::create(params);
  std::vector<EdgeSizeLaw> laws;
  std::vector<Vec3> sources;
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(controls))));
  for (int k = 0; k < controls; ++k) {
    laws.push_back(law);
    sources.emplace_back(1000.0 * (k % columns + 0.5) / columns, 1000.0 * (k / columns + 0.5) / columns, 0.0);
  }
  return SourceSizeField(std::move(laws), std::move(sources), 4.0);
}

void BM_SourceSizeField_size_at(benchmark::State& state) {
  const SourceSizeField field = grid_field(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::vector<Vec3> points(4096);
  for (auto& p : points) p = Vec3(u(rng), u(rng), 0.0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.size_at(points[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["controls"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_SourceSizeField_size_at)->Arg(1)->Arg(20)->Arg(200);

}  // namespace
}  // namespace bicameral
