# The browser page against the real server: one headless Debian Chromium
# (playwright-core) drives client/web through its gateway to
# bicameral-server on loopback (client/web/test/page.test.mjs, node --test).
# bicameral_msh_digest reads the page's MSH download with our own reader;
# web_gateway checks the gateway alone (client/web/test/gateway.test.mjs).
if(NOT BICAMERAL_WEB)
  return()
endif()
add_executable(bicameral_msh_digest msh_digest.cpp)
target_link_libraries(bicameral_msh_digest PRIVATE bicameral_io)
add_test(NAME web_page_browser
  COMMAND ${BICAMERAL_NODE} --test --test-reporter=spec ${PROJECT_SOURCE_DIR}/client/web/test/page.test.mjs)
set_tests_properties(web_page_browser PROPERTIES
  TIMEOUT 300 LABELS "web"
  ENVIRONMENT "BICAMERAL_BUILD_DIR=${CMAKE_BINARY_DIR};BICAMERAL_MSH_DIGEST=$<TARGET_FILE:bicameral_msh_digest>")
# The gateway alone: TLS upstream, token pass-through, Connect JSON, probes, flags.
add_test(NAME web_gateway
  COMMAND ${BICAMERAL_NODE} --test --test-reporter=spec ${PROJECT_SOURCE_DIR}/client/web/test/gateway.test.mjs)
set_tests_properties(web_gateway PROPERTIES TIMEOUT 120 LABELS "web"
  ENVIRONMENT "BICAMERAL_BUILD_DIR=${CMAKE_BINARY_DIR}")
