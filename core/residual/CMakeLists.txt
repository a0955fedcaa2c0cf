# The residual chamber (issue 5): its H-shock-limited size field (a geodesic
# fast march on a background mesh of the face) and its all-quad mesher.
add_library(bicameral_residual STATIC
  background_mesh.cpp
  march_sizes.cpp
  mesh_planar_domain_quads.cpp
  residual_size_field.cpp
  split_into_quads.cpp)
target_link_libraries(bicameral_residual PUBLIC bicameral_front bicameral_mesh bicameral_geom
  absl::status absl::statusor absl::strings)
