# Element quality and size-conformity statistics (DESIGN.md §7).
add_library(bicameral_quality STATIC
  histogram.cpp
  quantile_sketch.cpp
  triangle_metrics.cpp
  quad_metrics.cpp
  measure_quality.cpp
  merge_quality.cpp
  quality_json.cpp
)
target_link_libraries(bicameral_quality PUBLIC bicameral_mesh nlohmann_json::nlohmann_json absl::flat_hash_map)
