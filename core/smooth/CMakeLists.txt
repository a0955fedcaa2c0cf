# Smoothing of finished meshes. Uses the plain mesh and size-field types of
# core/front (header only); the front mesher links this library, not the
# other way round.
add_library(bicameral_smooth STATIC smooth_mesh.cpp flip_valence.cpp collapse_short_edges.cpp)
target_link_libraries(bicameral_smooth PUBLIC bicameral_mesh bicameral_geom absl::status absl::strings)
