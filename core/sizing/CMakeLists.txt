# Sizing stage: the bicameral edge size law, H-shock gradation limiting and
# node placement by integrating 1/h (DESIGN.md §3, §4).
add_library(bicameral_sizing STATIC
  combined_size.cpp
  edge_size_law.cpp
  hshock.cpp
  place_nodes.cpp
  polyline.cpp
  source_size_field.cpp
)
target_link_libraries(bicameral_sizing PUBLIC bicameral_mesh absl::strings)
