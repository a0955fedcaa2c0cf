# The 2D frontal-Delaunay mesher: validation, constrained Delaunay
# triangulation of the boundary loops, frontal refinement, shape clean-up,
# then smoothing (core/smooth).
add_library(bicameral_front STATIC
  constrained_delaunay.cpp
  delaunay_flips.cpp
  frontal_insertion.cpp
  mesh_planar_domain.cpp
  refine_shapes.cpp
  triangulation.cpp
  validate_planar_domain.cpp)
target_link_libraries(bicameral_front PUBLIC bicameral_mesh bicameral_geom bicameral_smooth
  absl::status absl::statusor absl::strings)
