// File: place_nodes_bench.cpp
// Edge discretization (place_nodes: adaptive quadrature of 1/h, Newton for
// each node) on an edge of length L with a source at one end: the Fig. 19
// law (s_l 0.5, R 5, s_g 8) and a fine one (s_l 0.25, R 6, s_g 4), plus a
// uniform size for reference.
#include <benchmark/benchmark.h>

#include "core/sizing/edge_size_law.h"
#include "core/sizing/place_nodes.h"

namespace bicameral {
namespace {

void BM_place_nodes_law(benchmark::State& state) {
  const double length = static_cast<double>(state.range(0));
  EdgeSizeLawParams p;
  p.local_size = state.range(1) == 0 ? 0.5 : 0.25;
  p.radius = state.range(1) == 0 ? 5 : 6;
  p.global_size = state.range(1) == 0 ? 8 : 4;
  const EdgeSizeLaw law = *EdgeSizeLaw::create(p);
  NodePlacementOptions options;
  options.breakpoints = {p.radius, law.stage_two_end(), law.reaches_global_at()};
  std::size_t nodes = 0;
  for (auto _ : state) {
    auto arcs = place_nodes(length, [&](double s) { return law.size_at(s); }, options);
    if (!arcs.ok()) {
      state.SkipWithError(std::string(arcs.status().message()).c_str());
      return;
    }
    nodes = arcs->size();
    benchmark::DoNotOptimize(arcs->data());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["nodes_per_s"] =
      benchmark::Counter(static_cast<double>(nodes) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_place_nodes_law)->Args({100, 0})->Args({1000, 1})->Args({10000, 1})->Unit(benchmark::kMicrosecond);

void BM_place_nodes_uniform(benchmark::State& state) {
  const double length = static_cast<double>(state.range(0));
  std::size_t nodes = 0;
  for (auto _ : state) {
    auto arcs = place_nodes(length, [](double) { return 1.0; }, NodePlacementOptions{});
    nodes = arcs.ok() ? arcs->size() : 0;
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes_per_s"] =
      benchmark::Counter(static_cast<double>(nodes) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_place_nodes_uniform)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bicameral
