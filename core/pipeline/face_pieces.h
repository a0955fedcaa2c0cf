// File: face_pieces.h
// One large face cut into pieces that are meshed on their own (chambers,
// residual, smoothing), in parallel, so that a single face can use every
// core. The cuts are chords: straight segments between two loop nodes of the
// piece being cut, across its interior, discretized once along the residual
// size law (the request's field, capped by the H-shock rise from the loop
// spacing nearby), so both sides share the chord's nodes and conform.
//
// A piece is cut in two by a line across its longer side, at the line that
// halves its estimated element count (a grid of the request's field over the
// face), until every piece holds at most SplitOptions::max_piece_elements;
// near that line, the first one is taken whose chords each keep clear of the
// piece's holes, its other loop nodes, its embedded points and chambers
// (zone plus a margin) and meet the boundary at 45° or more. A piece no line
// can cut stays whole. The pieces depend on the face and the request only,
// never on the thread count, so neither does the mesh.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/cancel.h"
#include "core/chamber/local_chamber.h"
#include "core/mesh/size_field.h"
#include "core/pipeline/face_loops.h"

namespace bicameral {

struct SplitOptions {
  // Estimated triangles per piece, at most (0 = never split): a part due k
  // pieces is cut into floor(k / 2) and the rest by estimate.
  double max_piece_elements = 100000;
  int max_depth = 16;  // bisections, at most
};

struct FacePieces {
  // New nodes on the chords; in the merged face mesh they follow the face's
  // loop nodes: chord node k is merged point loops.boundary_nodes + k.
  std::vector<Vec2> chord_points;
  struct Piece {
    // The piece's loops (outer first, counter-clockwise; holes clockwise)
    // over points of its own, and its embedded sources; node_ids and
    // points3 are empty.
    FaceLoops loops;
    // #loops.boundary_nodes: the merged index of each loop node.
    std::vector<int> merged;
    // Indices into the face's chambers, and each one with its boundary
    // node indices (source_point, side_a, side_b) in the piece's points.
    std::vector<int> chamber_index;
    std::vector<LocalChamber> chambers;
  };
  // One piece per part; empty when the face stays whole.
  std::vector<Piece> pieces;
};

// @param[in] loops     the face's loops and embedded sources (face_loops.h)
// @param[in] chambers  face_chambers() of the face
// @param[in] size      the request's size field in the chart, in the
//                      mesher's units (triangle sizes)
// @param[in] cap       the largest size the residual takes (mesher's units)
// @param[in] gradient  ln(beta) of the residual field (mesher's units)
// @param[in] cancel    optional; polled at every cut and chord
// @return the pieces, or none (face whole) when the face is small enough or
//         cannot be cut; the cancel token's status.
absl::StatusOr<FacePieces> split_face(const FaceLoops& loops, const std::vector<LocalChamber>& chambers,
                                      const SizeField2& size, double cap, double gradient,
                                      const SplitOptions& options, const CancelToken* cancel = nullptr);

}  // namespace bicameral
