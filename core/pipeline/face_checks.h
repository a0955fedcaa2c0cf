// File: face_checks.h
// What makes a face mesh an answer rather than an error. A mesh with
// elements thinner than kMinElementAngleDeg is no use to an analysis (its
// stiffness is ill-conditioned, its interpolation error unbounded), and the
// mesher never makes one unless the input forces it: the fronts place no
// triangle under min(25°, 0.9 × the corner it grows from) and smoothing keeps
// the worst angle; thin elements come from a boundary corner or a strip
// narrower than the size asks (issue 25: one flipped bit of a coordinate made
// a needle of 0.00006° and 1.97 million elements, min angle 0.00°, returned
// as a mesh). So such a face fails, before meshing when its input corners
// already say so, after meshing otherwise, naming the face and the place.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/surface.h"
#include "core/pipeline/mesh_face.h"
#include "core/topology/topology.h"

namespace bicameral {

// Under this, an element (or a boundary corner, which forces one) is no mesh.
// Thin but usable strips stay above it: the 0.3-wide strips of the CAD
// sample narrow_faces at s_g 4 mesh at 4.6°.
inline constexpr double kMinElementAngleDeg = 1.0;

// FailedPrecondition naming the face, the input node and its angle when a
// face's boundary has a corner (the sum of the face's triangle angles at a
// boundary node, so measured on the surface) under kMinElementAngleDeg.
absl::Status check_face_corners(const Surface& surface, const Topology& topology, const std::vector<int>& faces);

// The bound on a face's element count: a triangle mesh of a face with B
// boundary nodes, I interior nodes and H holes has T = 2I + B + 2H - 2
// triangles (Euler). At the size field's spacing I is about E / 2 (E: the
// area over the ideal element's, estimate_elements), so T is about E + B; a
// mesh whose edges all stay above 1/sqrt(2) of their size (the low end of the
// conformity band) has at most twice the interior nodes, T <= 2E + B + 2H.
// Four times that is the bound: only a mesh that does not follow its size
// field passes it (twice was met by good meshes where E, from the input
// triangles' node sizes, underestimates a graded refinement: narrow_faces in
// quads at s_g 6, 2,265 elements over 1,944). Quads (E over h², split from
// triangle pairs) fit the same bound.
std::uint64_t face_element_bound(const PreparedSurface& prepared, int face_index);

// The checks of a meshed face, in order: Internal for an inverted element (a
// bug), FailedPrecondition naming the place of the thinnest element for an
// element under kMinElementAngleDeg or of zero area, Internal for more
// elements than face_element_bound.
// @param[in] faces  indices into prepared.topology.faces of the faces the
//                   result was meshed from (a group's: their bounds add up)
absl::Status check_face_result(const PreparedSurface& prepared, const std::vector<int>& faces,
                               const FaceResult& result);

}  // namespace bicameral
