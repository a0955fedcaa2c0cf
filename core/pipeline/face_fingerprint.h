// File: face_fingerprint.h
// A digest per face of everything its mesh is made from, so that a client
// that edits a request (the browser page's "edit and see") re-meshes only
// the faces whose digest changed, as face jobs on the new boundary, and
// keeps the others node for node.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/pipeline/prepare_surface.h"

namespace bicameral {

// One digest per topology face (topology order). What a face's mesh
// depends on (mesh_face.cpp), all of it hashed:
//   * the request's global values: s_g, element type, beta, smoothing, the
//     largest size asked for (the residual field's cap), whether any
//     chamber is layered (which size field the residual follows), and the
//     whole input surface (charts, chamber charts across faces);
//   * the discretization of the face's edges (positions, arc lengths,
//     targets, virtual vertex nodes, vertex ids, the controls on each edge),
//     but not the global ids of edge-interior nodes, which shift when any
//     other edge gains or loses nodes: a client renumbers a kept face's
//     boundary nodes edge by edge;
//   * every control that reaches the face, with its index, settings and
//     resolved source: its source is on the face, or its law is on one of
//     the face's edges, or the face's bounding box comes nearer its source
//     than the law's reach (the distance past which the law is s_g, in the
//     request's size field and in the layered chambers' one). The bounding
//     box holds every point the mesher and the quality stage evaluate a size
//     at (they lie on the face's triangles or on chords between them), so a
//     control outside it cannot change the face.
// Equal digests mean equal meshes up to that renumbering (FNV-1a 64: not a
// cryptographic hash; a collision is astronomically unlikely, not impossible).
std::vector<std::uint64_t> face_fingerprints(const PreparedSurface& prepared);

// One digest per output face id (increasing ids): its group's faces are
// meshed together, so a change to any of them changes every id of the group.
// A group of one face keeps that face's digest.
std::vector<std::pair<int, std::uint64_t>> face_id_fingerprints(const PreparedSurface& prepared);

}  // namespace bicameral
