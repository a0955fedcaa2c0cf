add_library(bicameral_flatten STATIC
  face_chart.cpp planar_frame.cpp
  face_disc.cpp nested_dissection.cpp least_squares_conformal_map.cpp fixed_boundary_map.cpp boundary_first_map.cpp check_embedding.cpp flatten_face.cpp
  triangle_grid3.cpp uv_locator.cpp flattened_chart.cpp measure_fidelity.cpp local_chart.cpp map_back.cpp node_size_field.cpp smooth_surface.cpp)
target_link_libraries(bicameral_flatten PUBLIC
  bicameral_mesh bicameral_geom bicameral_topology Eigen3::Eigen absl::str_format absl::flat_hash_map)
