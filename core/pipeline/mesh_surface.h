// File: mesh_surface.h
// Runs every per-face job of a prepared surface in parallel and folds the
// results into a summary. The CLI's embedded mode uses it as is; the server
// schedules the same mesh_face jobs on its shared pool instead.
#pragma once

#include <functional>
#include <memory>

#include "absl/status/status.h"
#include "core/pipeline/mesh_group.h"

namespace bicameral {

struct SurfaceSummary {
  int faces = 0;
  std::uint64_t nodes = 0;     // unique nodes over all faces
  std::uint64_t elements = 0;
  QualityStats quality;        // merged over all faces
  // Worst over the curved faces (each field its own largest value: the
  // *_distortion means are the largest face mean); curved_faces = 0: none.
  int curved_faces = 0;
  ChartFidelity fidelity;
  double wall_seconds = 0;
};

// Folds face results into a summary, in any order: the qualities are merged
// in face-id order at finish, so the summary's floating-point sums (means)
// do not depend on which face finished first, or on which replica.
class SummaryBuilder {
 public:
  explicit SummaryBuilder(std::int64_t boundary_nodes) : boundary_nodes_(boundary_nodes) {}
  void add(const FaceResult& face);
  SurfaceSummary finish(double wall_seconds) const;

 private:
  std::int64_t boundary_nodes_;
  SurfaceSummary summary_;
  std::uint64_t interior_nodes_ = 0;
  std::vector<std::int64_t> shared_ids_;  // of faces that share interior nodes, counted once at finish
  std::vector<std::pair<int, QualityStats>> qualities_;  // by face id, merged at finish
};

// Runs body(0) .. body(count - 1) on up to `threads` workers (0 = all
// cores), one item per task, and returns when all are done. The bodies run
// concurrently: they synchronize what they share themselves.
void parallel_for_each(int count, int threads, const std::function<void(int)>& body);

// Meshes prepared.groups_to_mesh with up to `threads` workers (0 = all
// cores), calling on_face (serialized: never concurrently) for each output
// face as its group finishes. After the first failing group no new group
// starts; its status is returned.
absl::Status mesh_all_faces(const PreparedSurface& prepared, int threads, const CancelToken* cancel,
                            const std::function<void(FaceResult&&)>& on_face);

}  // namespace bicameral
