// Flattening a curved face of about 10^5 triangles (issue 6's figure:
// under 1 s here): chart_face end to end, and its stages alone. The face is
// a spherical cap (non-developable, so the conformal solve does real work).
//   build/release/tests/bench/bicameral_flatten_bench [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/flatten/boundary_first_map.h"
#include "core/flatten/face_chart.h"
#include "core/flatten/fixed_boundary_map.h"
#include "core/flatten/flatten_face.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

struct Face {
  Surface surface;
  TopoFace face;
};

// Radius 30, polar angle 60°, edge 0.25: 104,409 triangles.
const Face& cap() {
  static const Face f = [] {
    Face out{test::sphere_zone(30, M_PI / 3, 0.25), {}};
    out.face.id = 1;
    for (int t = 0; t < static_cast<int>(out.surface.triangles.size()); ++t) out.face.triangles.push_back(t);
    return out;
  }();
  return f;
}

void count(benchmark::State& state) {
  state.counters["triangles"] = static_cast<double>(cap().face.triangles.size());
}

// What mesh_face pays per curved face before meshing: planarity test,
// disc, conformal solve, embedding check, point-location grids.
void BM_ChartFace(benchmark::State& state) {
  for (auto _ : state) {
    auto chart = chart_face(cap().surface, cap().face);
    if (!chart.ok()) state.SkipWithError(chart.status().ToString().c_str());
    benchmark::DoNotOptimize(chart);
  }
  count(state);
}
BENCHMARK(BM_ChartFace)->Unit(benchmark::kMillisecond);

void BM_FlattenFace(benchmark::State& state) {
  for (auto _ : state) {
    auto f = flatten_face(cap().surface, cap().face);
    if (!f.ok()) state.SkipWithError(f.status().ToString().c_str());
    benchmark::DoNotOptimize(f);
  }
  count(state);
}
BENCHMARK(BM_FlattenFace)->Unit(benchmark::kMillisecond);

void BM_BoundaryFirstSolve(benchmark::State& state) {
  const auto disc = make_face_disc(cap().surface, cap().face);
  for (auto _ : state) benchmark::DoNotOptimize(boundary_first_map(*disc));
  count(state);
}
BENCHMARK(BM_BoundaryFirstSolve)->Unit(benchmark::kMillisecond);

// The guaranteed fallback (outer loop on a circle, DMA blend, sparse LU).
void BM_FixedBoundarySolve(benchmark::State& state) {
  const auto disc = make_face_disc(cap().surface, cap().face);
  for (auto _ : state) benchmark::DoNotOptimize(fixed_boundary_map(*disc, FixedBoundaryOptions{}));
  count(state);
}
BENCHMARK(BM_FixedBoundarySolve)->Unit(benchmark::kMillisecond);

// One size-field query of the mesher in the chart: to_3d and stretch_at.
void BM_ChartQuery(benchmark::State& state) {
  auto chart = chart_face(cap().surface, cap().face);
  double sum = 0;
  int i = 0;
  for (auto _ : state) {
    const double a = 0.618 * i, r = 20.0 * std::sqrt((i % 1000) / 1000.0);
    const Vec2 q(r * std::cos(a), r * std::sin(a));
    sum += (*chart)->to_3d(q).z() + (*chart)->stretch_at(q);
    ++i;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_ChartQuery);

}  // namespace
}  // namespace bicameral
