# The pipeline: the whole-surface stages once per request (prepare_surface),
# then one job per face (mesh_face) calling the stages in the paper's order.
add_library(bicameral_pipeline STATIC prepare_surface.cpp face_loops.cpp face_pieces.cpp face_piece_geometry.cpp
  mesh_face.cpp mesh_pieces.cpp mesh_surface.cpp parallel_within.cpp face_fingerprint.cpp face_checks.cpp)
target_link_libraries(bicameral_pipeline PUBLIC
  bicameral_mesh bicameral_validate bicameral_topology bicameral_sizing bicameral_boundary
  bicameral_flatten bicameral_front bicameral_chamber bicameral_residual bicameral_quad bicameral_quality bicameral_smooth TBB::tbb
  absl::str_format)
