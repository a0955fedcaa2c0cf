add_library(bicameral_pipeline STATIC prepare_surface.cpp mesh_face.cpp mesh_surface.cpp face_checks.cpp)
target_link_libraries(bicameral_pipeline PUBLIC
  bicameral_mesh bicameral_validate bicameral_topology bicameral_sizing bicameral_boundary
  bicameral_flatten bicameral_front bicameral_chamber bicameral_residual bicameral_quality TBB::tbb
  absl::str_format)
