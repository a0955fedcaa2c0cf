add_library(bicameral_geom STATIC predicates.cpp)
target_include_directories(bicameral_geom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bicameral_geom PUBLIC Eigen3::Eigen)
# The exact predicates rely on every product and sum being rounded on its
# own; a fused multiply-add would break the error-free transformations.
# PUBLIC: their filters are inline in predicates.h, compiled where they are used.
target_compile_options(bicameral_geom PUBLIC -ffp-contract=off)
