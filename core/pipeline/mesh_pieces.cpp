// File: mesh_pieces.cpp
#include "core/pipeline/mesh_pieces.h"

#include "core/chamber/lay_chambers.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/parallel_within.h"
#include "core/pipeline/seam_band.h"

namespace bicameral {
namespace {

// Appends one piece's mesh to the face's: its loop nodes are merged points
// already, its other points are appended; chamber pair groups are renumbered
// to the face's chamber indices.
void append_piece(const FacePieces::Piece& piece, const ZonedMesh2& z, ZonedMesh2& out) {
  std::vector<int> index(z.mesh.points.size());
  for (std::size_t i = 0; i < z.mesh.points.size(); ++i) {
    if (i < piece.merged.size()) {
      index[i] = piece.merged[i];
      continue;
    }
    index[i] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(z.mesh.points[i]);
    out.source_of_point.push_back(z.source_of_point[i]);
  }
  for (std::size_t t = 0; t < z.mesh.triangles.size(); ++t) {
    const auto& tr = z.mesh.triangles[t];
    out.mesh.triangles.push_back({index[tr[0]], index[tr[1]], index[tr[2]]});
    out.zones.push_back(z.zones[t]);
    int group = z.pair_group[t];
    if (group > 0) {
      const int chamber = (group - 1) / kLayersPerChamberGroup, layer = (group - 1) % kLayersPerChamberGroup;
      group = 1 + piece.chamber_index[chamber] * kLayersPerChamberGroup + layer;
    }
    out.pair_group.push_back(group);
    out.settle.push_back(t < z.settle.size() ? z.settle[t] : 0);
  }
}

}  // namespace

absl::StatusOr<ZonedMesh2> mesh_pieces(const FaceLoops& loops, const FacePieces& pieces, const MeshPart& mesh_part,
                                       const MeshDomains& mesh_domains, int seam_passes,
                                       const CancelToken* cancel) {
  const int count = static_cast<int>(pieces.pieces.size());
  std::vector<absl::StatusOr<ZonedMesh2>> meshes(count, absl::UnknownError("not meshed"));
  parallel_within(count, [&](int i) {
    // Once cancelled, a piece not yet begun is skipped rather than begun.
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) {
        meshes[i] = s;
        return;
      }
    }
    meshes[i] = mesh_part(pieces.pieces[i].loops, pieces.pieces[i].chambers);
  });
  for (const auto& m : meshes)
    if (!m.ok()) return m.status();
  ZonedMesh2 out;
  out.mesh.points.assign(loops.domain.points.begin(), loops.domain.points.begin() + loops.boundary_nodes);
  out.mesh.points.insert(out.mesh.points.end(), pieces.chord_points.begin(), pieces.chord_points.end());
  out.source_of_point.assign(out.mesh.points.size(), -1);
  for (int i = 0; i < count; ++i) append_piece(pieces.pieces[i], *meshes[i], out);
  if (seam_passes > 0) {
    std::vector<char> seeds(out.mesh.points.size(), 0);
    for (std::size_t k = 0; k < pieces.chord_points.size(); ++k) seeds[loops.boundary_nodes + k] = 1;
    BICAMERAL_RETURN_IF_ERROR(remesh_seam_band(out, static_cast<int>(loops.boundary_nodes), seeds, mesh_domains,
                                               seam_passes, cancel));
  }
  return out;
}

}  // namespace bicameral
