# libFuzzer targets (clang, the "fuzz" preset). Each runs for a bounded time
# under ctest, from a seed corpus, with ASan + UBSan; new inputs it finds go
# to a scratch corpus in the build tree. An input running past -timeout is a
# finding (a hang): 30 s, as the quad swaps' scaled Jacobians run about 50
# times slower under the fuzzer's comparison tracing (the seed
# thin_cylinder_strip_quads: 0.14 s in Release, 7.4 s of CPU here, 18 s wall
# on a loaded machine).
set(BICAMERAL_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzzer runs under ctest")
function(bicameral_fuzzer)
  cmake_parse_arguments(F "" "NAME;CORPUS" "LIBS" ${ARGN})
  add_executable(${F_NAME} ${F_NAME}.cc)
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS})
  target_include_directories(${F_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/found_${F_NAME})
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME ${F_NAME}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
            $<TARGET_FILE:${F_NAME}> -max_total_time=${BICAMERAL_FUZZ_SECONDS} -timeout=30 -rss_limit_mb=2048
            -print_final_stats=1 ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_CORPUS})
  set_tests_properties(${F_NAME} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

bicameral_fuzzer(NAME fuzz_read_msh CORPUS msh LIBS bicameral_io)
bicameral_fuzzer(NAME fuzz_read_surface CORPUS surface LIBS bicameral_io)
bicameral_fuzzer(NAME fuzz_validate CORPUS validate LIBS bicameral_validate)
bicameral_fuzzer(NAME fuzz_mesh_face CORPUS mesh_face LIBS bicameral_pipeline)
bicameral_fuzzer(NAME fuzz_face_job CORPUS face_job LIBS bicameral_pipeline)
bicameral_fuzzer(NAME fuzz_curved_face CORPUS curved_face LIBS bicameral_pipeline)
# The whole request path from raw bytes (parse, convert, prepare, mesh),
# under a deadline: needs the wire API (BICAMERAL_WITH_API).
if(TARGET bicameral_api)
  bicameral_fuzzer(NAME fuzz_request CORPUS request LIBS bicameral_api)
endif()
