# The service: translation (api/) and scheduling only.
add_library(bicameral_service STATIC mesher_service.cc admission.cc auth.cc server_stats.cc tls.cc
  listen_address.cc parse_request.cc)
target_include_directories(bicameral_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bicameral_service PUBLIC bicameral_api spdlog::spdlog TBB::tbb)

add_executable(bicameral-server main.cc)
target_link_libraries(bicameral-server PRIVATE bicameral_service gRPC::grpc++_reflection
  absl::flags absl::flags_parse absl::flags_usage)
install(TARGETS bicameral-server RUNTIME DESTINATION bin)

# Container health probe (grpc.health.v1 Check), no Python needed.
add_executable(bicameral-health health_probe.cc)
target_link_libraries(bicameral-health PRIVATE bicameral_health_proto absl::flags absl::flags_parse)
install(TARGETS bicameral-health RUNTIME DESTINATION bin)
