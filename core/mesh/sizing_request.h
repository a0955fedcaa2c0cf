// File: sizing_request.h
// The bicameral sizing request in core terms: a global size plus local
// controls (hotspots), each with its local chamber and transition options.
// Mirrors bicameral.v1.SizingRequest field by field; api/convert.cc
// translates one into the other.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geom/vec.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

enum class SourceKind { kFaceVertex, kEdgePoint, kFacePoint };
enum class ChamberShape { kDefault, kCircle, kSquare };
enum class LayerFunction { kConstant, kRamp, kSinusoidal, kParabolic, kFibonacci, kExplicit };
enum class TransitionKind { kStaged, kImmediate };
enum class StageTwoKind { kParabolic, kLinear, kGeometric };
enum class TriangleShape { kEquilateral, kRight };

struct LocalControl {
  SourceKind kind = SourceKind::kFacePoint;
  Vec3 location = Vec3::Zero();
  std::int64_t topology_ref = 0;  // 0 = resolve by location
  double local_size = 0;          // s_l
  double radius = 0;              // R
  ChamberShape shape = ChamberShape::kDefault;
  Vec3 direction = Vec3::Zero();  // quads; zero = default
  // Chamber size function g(r): linear from local_size to end_size at R when
  // end_size > 0, constant otherwise.
  double chamber_end_size = 0;
  LayerFunction layer_function = LayerFunction::kConstant;
  int layer_count = 0;              // 0 = as many as fit
  std::vector<double> layer_radii;  // kExplicit
  TransitionKind transition = TransitionKind::kStaged;
  StageTwoKind stage_two = StageTwoKind::kParabolic;
  TriangleShape triangle_shape = TriangleShape::kEquilateral;
  // Rows of the chamber beyond R, each at most beta times as thick as the
  // one before (0: the residual's H-shock field is the only transition).
  int transition_layers = 0;
};

struct SizingRequest {
  double global_size = 0;  // s_g
  ElementType element_type = ElementType::kTriangle;
  double beta = 1.4;       // H-shock bound
  std::vector<LocalControl> local_controls;
  // Geometry-aware sizing (core/sizing/geometric_sizes.h): segments per full
  // circle on curved faces and edges (0 = no curvature sizing), and the floor
  // of the geometric sizes (0 = none).
  int curvature_segments = 16;
  double min_size = 0;
  // Faces narrower than this are meshed as one face with a neighbour
  // (virtual topology); 0 = off.
  double small_feature_tolerance = 0;
};

// Something prepare_surface changed in the request to mesh it, for the caller.
struct RequestWarning {
  std::string field;    // e.g. "sizing.local_controls[2]"
  std::string message;
};

struct MeshOptions {
  bool smoothing = true;
  bool statistics_only = false;
  std::uint64_t element_budget = 0;  // 0 = no budget beyond the caller's limit
  bool include_edge_discretization = false;
  bool discretize_only = false;  // prepare the surface, mesh no face
  bool include_surface = false;  // the client wants the surface as read back
  double feature_angle_deg = 30.0;
  // A face estimated above this many triangles is meshed in pieces, in
  // parallel (core/pipeline/face_pieces.h). Not a request option: the
  // default suits any thread count (the pieces never depend on it); tests
  // lower it to cut small faces.
  double max_piece_elements = 100000;
};

}  // namespace bicameral
