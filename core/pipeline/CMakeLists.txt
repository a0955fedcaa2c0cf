# The pipeline: the whole-surface stages once per request (prepare_surface),
# then one job per face group (mesh_group: mesh_face on each face, calling the
# stages in the paper's order, then the group's faces sewn and split by id).
add_library(bicameral_pipeline STATIC prepare_surface.cpp face_loops.cpp face_pieces.cpp face_piece_geometry.cpp
  mesh_face.cpp mesh_group.cpp mesh_pieces.cpp mesh_surface.cpp seam_band.cpp parallel_within.cpp face_fingerprint.cpp face_checks.cpp
  sew_pieces.cpp smooth_seams.cpp)
target_link_libraries(bicameral_pipeline PUBLIC
  bicameral_mesh bicameral_validate bicameral_topology bicameral_sizing bicameral_boundary
  bicameral_flatten bicameral_front bicameral_chamber bicameral_residual bicameral_quad bicameral_quality bicameral_smooth TBB::tbb
  absl::str_format absl::flat_hash_map absl::flat_hash_set)
