add_library(bicameral_topology STATIC build_topology.cpp cut_closed_faces.cpp face_regions.cpp merge_narrow_faces.cpp
                                      triangle_adjacency.cpp)
target_link_libraries(bicameral_topology PUBLIC bicameral_mesh absl::str_format absl::flat_hash_map)
