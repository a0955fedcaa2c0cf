// File: mesh_surface.cpp
#include "core/pipeline/mesh_surface.h"

#include <algorithm>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "core/quality/merge_quality.h"

namespace bicameral {

void SummaryBuilder::add(const FaceResult& face) {
  ++summary_.faces;
  summary_.elements += face.mesh.element_count();
  for (std::int64_t id : face.mesh.node_ids) {
    if (id < boundary_nodes_) continue;
    if (face.shares_interior_nodes) shared_ids_.push_back(id);
    else ++interior_nodes_;
  }
  qualities_.emplace_back(face.mesh.face_id, face.quality);
  if (face.curved) {
    ChartFidelity& w = summary_.fidelity;
    const ChartFidelity& f = face.fidelity;
    if (summary_.curved_faces++ == 0) {
      w = f;
    } else {
      w.bounding_box_diagonal = std::max(w.bounding_box_diagonal, f.bounding_box_diagonal);
      w.max_node_distance = std::max(w.max_node_distance, f.max_node_distance);
      w.max_node_distance_relative = std::max(w.max_node_distance_relative, f.max_node_distance_relative);
      w.max_vertex_distance = std::max(w.max_vertex_distance, f.max_vertex_distance);
      w.max_vertex_distance_relative = std::max(w.max_vertex_distance_relative, f.max_vertex_distance_relative);
      w.triangles += f.triangles;
      w.flipped_triangles += f.flipped_triangles;
      w.max_angle_distortion = std::max(w.max_angle_distortion, f.max_angle_distortion);
      w.mean_angle_distortion = std::max(w.mean_angle_distortion, f.mean_angle_distortion);
      w.max_area_distortion = std::max(w.max_area_distortion, f.max_area_distortion);
      w.mean_area_distortion = std::max(w.mean_area_distortion, f.mean_area_distortion);
    }
  }
}

SurfaceSummary SummaryBuilder::finish(double wall_seconds) const {
  SurfaceSummary out = summary_;
  std::vector<const std::pair<int, QualityStats>*> order;
  for (const auto& q : qualities_) order.push_back(&q);
  std::sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
  for (const auto* q : order) merge_into(out.quality, q->second);
  std::vector<std::int64_t> shared = shared_ids_;
  std::sort(shared.begin(), shared.end());
  const auto distinct = std::unique(shared.begin(), shared.end()) - shared.begin();
  out.nodes = static_cast<std::uint64_t>(boundary_nodes_) + interior_nodes_ + static_cast<std::uint64_t>(distinct);
  out.wall_seconds = wall_seconds;
  return out;
}

void parallel_for_each(int count, int threads, const std::function<void(int)>& body) {
#if defined(__SANITIZE_THREAD__)
  // TSan builds: plain threads taking items from a shared counter. Debian's
  // libtbb is uninstrumented and recycles task memory between its workers
  // through its own pool, which TSan reports as races on TBB's objects (the
  // split ranges, the task bodies' copies) that no suppression can tell from
  // a race inside a body. This way every body is checked, under TSan's
  // full view of the synchronization.
  const int workers = std::min(count, threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) body(i);
    });
  for (std::thread& t : pool) t.join();
#else
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    // One item per task: faces differ in size by orders of magnitude.
    tbb::parallel_for(tbb::blocked_range<int>(0, count, 1),
                      [&](const tbb::blocked_range<int>& range) { body(range.begin()); }, tbb::simple_partitioner());
  });
#endif
}

absl::Status mesh_all_faces(const PreparedSurface& prepared, int threads, const CancelToken* cancel,
                            const std::function<void(FaceResult&&)>& on_face) {
  std::mutex mutex;  // guards first_error and serializes on_face
  absl::Status first_error;
  std::atomic<bool> failed{false};
  parallel_for_each(static_cast<int>(prepared.groups_to_mesh.size()), threads, [&](int k) {
    if (failed.load()) return;
    absl::StatusOr<std::vector<FaceResult>> result = mesh_group(prepared, prepared.groups_to_mesh[k], cancel);
    std::lock_guard<std::mutex> lock(mutex);
    if (!result.ok()) {
      if (!failed.exchange(true)) first_error = result.status();
      return;
    }
    if (failed.load()) return;
    for (FaceResult& face : *result) on_face(std::move(face));
  });
  return first_error;
}

}  // namespace bicameral
