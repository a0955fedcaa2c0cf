// File: proto_bench.cpp
// What the server does per streamed face: its chunks filled from the core
// mesh (FaceChunks) and serialized, for a 10^6-triangle FaceMesh; and the
// client's way back (ParseFromString + FaceAssembler).
#include <benchmark/benchmark.h>

#include "api/chunk_face.h"
#include "tests/bench/bench_meshes.h"

namespace bicameral {
namespace {

constexpr int kGrid = 708;  // 2·708² = 1,002,528 triangles

constexpr std::size_t kChunkBytes = 1u << 20;  // the server's default

std::vector<std::string> serialized_chunks(const FaceResult& face) {
  const FaceChunks chunks(face, /*statistics_only=*/false, kChunkBytes);
  std::vector<std::string> wire(chunks.size());
  v1::FaceMesh event;
  for (int k = 0; k < chunks.size(); ++k) {
    event.Clear();
    chunks.fill(k, &event);
    event.SerializeToString(&wire[k]);
  }
  return wire;
}

void BM_face_chunks_serialize(benchmark::State& state) {
  FaceResult face;
  face.mesh = bench::grid_face(kGrid);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::string> wire = serialized_chunks(face);
    bytes = 0;
    for (const std::string& w : wire) bytes += w.size();
    benchmark::DoNotOptimize(wire.data());
  }
  state.counters["elements"] = static_cast<double>(face.mesh.element_count());
  state.counters["wire_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["elements_per_s"] = benchmark::Counter(
      static_cast<double>(face.mesh.element_count()) * state.iterations(), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_face_chunks_serialize)->Unit(benchmark::kMillisecond);

void BM_parse_and_assemble(benchmark::State& state) {
  FaceResult face;
  face.mesh = bench::grid_face(kGrid);
  const std::vector<std::string> wire = serialized_chunks(face);
  std::size_t bytes = 0;
  for (const std::string& w : wire) bytes += w.size();
  v1::FaceMesh event;
  for (auto _ : state) {
    FaceAssembler assembler;
    bool done = false;
    for (const std::string& w : wire) {
      event.ParseFromString(w);
      done = assembler.add(event).value_or(false);
    }
    benchmark::DoNotOptimize(done);
  }
  state.counters["elements_per_s"] = benchmark::Counter(
      static_cast<double>(face.mesh.element_count()) * state.iterations(), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_parse_and_assemble)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bicameral
