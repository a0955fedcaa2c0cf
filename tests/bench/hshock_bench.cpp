// File: hshock_bench.cpp
// limit_hshock on an n x n grid (edges: rows, columns and one diagonal per
// cell), sizes s_g everywhere but a fine spot every 50 cells: the Dijkstra
// pass of DESIGN.md §4.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "core/sizing/hshock.h"

namespace bicameral {
namespace {

void BM_limit_hshock_grid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), side = n + 1;
  std::vector<Vec2> points;
  std::vector<double> sizes;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      points.emplace_back(i, j);
      sizes.push_back(i % 50 == 25 && j % 50 == 25 ? 0.05 : 8.0);
    }
  std::vector<std::array<int, 2>> edges;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const int a = j * side + i;
      if (i < n) edges.push_back({a, a + 1});
      if (j < n) edges.push_back({a, a + side});
      if (i < n && j < n) edges.push_back({a, a + side + 1});
    }
  for (auto _ : state) {
    auto limited = limit_hshock(points, edges, sizes, 1.4);
    if (!limited.ok()) {
      state.SkipWithError(std::string(limited.status().message()).c_str());
      return;
    }
    benchmark::DoNotOptimize(limited->data());
  }
  state.counters["vertices"] = static_cast<double>(points.size());
  state.counters["edges"] = static_cast<double>(edges.size());
  state.counters["vertices_per_s"] =
      benchmark::Counter(static_cast<double>(points.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_limit_hshock_grid)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bicameral
