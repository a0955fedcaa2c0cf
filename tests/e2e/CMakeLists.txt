# End-to-end tests against the real binaries on loopback.
bicameral_test(NAME bicameral_e2e_test SOURCES server_test.cpp production_test.cpp pictures_test.cpp scale_out_test.cpp
  hardening_test.cpp
  LIBS bicameral_api bicameral_io bicameral_health_proto bicameral_reflection_proto nlohmann_json::nlohmann_json LABELS server)
target_include_directories(bicameral_e2e_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bicameral_e2e_test PRIVATE
  BICAMERAL_SERVER_BINARY="$<TARGET_FILE:bicameral-server>"
  BICAMERAL_CLI_BINARY="$<TARGET_FILE:bicameral>")
add_dependencies(bicameral_e2e_test bicameral-server bicameral)
# pictures_test.cpp reads the PNGs back with cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(bicameral_e2e_test PRIVATE PkgConfig::CAIRO)
