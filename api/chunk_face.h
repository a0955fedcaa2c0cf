// File: chunk_face.h
// A face mesh on the wire in chunks under a byte budget, so that no message
// approaches gRPC's limits however large the face (see the chunk fields of
// FaceMesh in the proto). Both ends work on the core mesh directly: the
// server fills each chunk from the FaceResult as it sends it, the client
// appends each chunk to a FaceMesh as it arrives, so neither holds the whole
// face as a proto beside the mesh.
#pragma once

#include <cstddef>
#include <optional>

#include "absl/status/statusor.h"
#include "bicameral/v1/mesher.pb.h"
#include "core/pipeline/mesh_face.h"

namespace bicameral {

// The server side: the chunks of one meshed face. `face` must outlive it.
class FaceChunks {
 public:
  // @param[in] statistics_only  no node and element arrays (one event)
  // @param[in] chunk_bytes      target largest serialized size of one chunk
  //                             (>= 4 KiB)
  FaceChunks(const FaceResult& face, bool statistics_only, std::size_t chunk_bytes);

  // 1 when the whole face fits the budget (its event then has chunks = 0).
  int size() const { return chunks_; }
  // Event k of size(), in order: node and element ranges in order; the
  // quality, fidelity and time with the last.
  void fill(int k, v1::FaceMesh* out) const;

 private:
  const FaceResult& face_;
  std::optional<v1::FaceMesh> whole_;  // the face as one event, when it fits
  int nodes_per_chunk_ = 0, elements_per_chunk_ = 0, chunks_ = 1;
};

// The client side: the faces of one stream, each assembled from its events
// (one, or chunks 0 .. n-1 in order) into a core mesh for the writers.
class FaceAssembler {
 public:
  // Takes the next FaceMesh event of the stream; true once it completes a
  // face, which mesh() and stats() then hold until the next call.
  // DataLoss for chunks out of order or arrays of inconsistent shape.
  absl::StatusOr<bool> add(const v1::FaceMesh& event);

  FaceMesh& mesh() { return mesh_; }
  // The face's event without its arrays (id, type, time, quality).
  v1::FaceMesh& stats() { return stats_; }

 private:
  absl::Status append(const v1::FaceMesh& event);
  absl::Status finish(const v1::FaceMesh& last);

  FaceMesh mesh_;
  v1::FaceMesh stats_;
  std::uint32_t next_chunk_ = 0;  // 0: no face under way
  std::uint32_t max_index_ = 0;   // largest element node index so far
};

}  // namespace bicameral
