# Local chambers (chamber I): layered templates around each source, their
# advance layer by layer with collision, and the hand-off to the residual.
add_library(bicameral_chamber STATIC
  chamber_chart.cpp
  chamber_clearance.cpp
  chamber_template.cpp
  face_chambers.cpp
  grow_chambers.cpp
  lay_chambers.cpp
  lattice_patterns.cpp
  polar_patterns.cpp
  relax_chambers.cpp
  residual_domains.cpp
  ray_patterns.cpp
  row_patterns.cpp
  tidy_clusters.cpp)
target_link_libraries(bicameral_chamber PUBLIC
  bicameral_mesh bicameral_geom bicameral_sizing bicameral_boundary bicameral_flatten absl::str_format
  absl::flat_hash_map absl::flat_hash_set)
