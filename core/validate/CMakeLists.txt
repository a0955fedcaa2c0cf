# Validation of untrusted input surfaces (the first pipeline stage).
add_library(bicameral_validate STATIC validate_surface.cpp validate_sizing.cpp)
target_link_libraries(bicameral_validate PUBLIC bicameral_mesh bicameral_geom absl::status absl::strings
  absl::str_format)
