add_library(bicameral_flatten STATIC planar_frame.cpp)
target_link_libraries(bicameral_flatten PUBLIC bicameral_mesh absl::str_format)
