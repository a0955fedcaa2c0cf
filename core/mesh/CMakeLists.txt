# Plain data types shared by every stage (header only).
add_library(bicameral_mesh INTERFACE)
target_include_directories(bicameral_mesh INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(bicameral_mesh INTERFACE bicameral_geom absl::status absl::statusor)
