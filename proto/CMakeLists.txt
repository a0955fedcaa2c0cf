# The wire API. Generated code only; core/ never includes it.
add_library(bicameral_proto STATIC bicameral/v1/mesher.proto)
target_link_libraries(bicameral_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(bicameral_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET bicameral_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
protobuf_generate(TARGET bicameral_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})

# grpc.health.v1 client stubs (the server side is built into libgrpc++),
# from Debian's grpc-proto package; used by the CLI and the tests.
set(HEALTH_PROTO /usr/share/grpc-proto/grpc/health/v1/health.proto)
set(HEALTH_OUT ${CMAKE_CURRENT_BINARY_DIR}/grpc/health/v1)
add_custom_command(
  OUTPUT ${HEALTH_OUT}/health.pb.cc ${HEALTH_OUT}/health.pb.h
         ${HEALTH_OUT}/health.grpc.pb.cc ${HEALTH_OUT}/health.grpc.pb.h
  COMMAND protobuf::protoc --cpp_out=${CMAKE_CURRENT_BINARY_DIR} --grpc_out=${CMAKE_CURRENT_BINARY_DIR}
          --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
          -I/usr/share/grpc-proto ${HEALTH_PROTO}
  DEPENDS ${HEALTH_PROTO}
  COMMENT "Generating grpc.health.v1 stubs")
add_library(bicameral_health_proto STATIC
  ${HEALTH_OUT}/health.pb.cc ${HEALTH_OUT}/health.grpc.pb.cc)
target_link_libraries(bicameral_health_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(bicameral_health_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# grpc.reflection.v1alpha client stubs (the service Debian's grpc++_reflection
# serves), for the tests that ask the server which services it has.
set(REFLECTION_PROTO /usr/share/grpc-proto/grpc/reflection/v1alpha/reflection.proto)
set(REFLECTION_OUT ${CMAKE_CURRENT_BINARY_DIR}/grpc/reflection/v1alpha)
add_custom_command(
  OUTPUT ${REFLECTION_OUT}/reflection.pb.cc ${REFLECTION_OUT}/reflection.pb.h
         ${REFLECTION_OUT}/reflection.grpc.pb.cc ${REFLECTION_OUT}/reflection.grpc.pb.h
  COMMAND protobuf::protoc --cpp_out=${CMAKE_CURRENT_BINARY_DIR} --grpc_out=${CMAKE_CURRENT_BINARY_DIR}
          --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
          -I/usr/share/grpc-proto ${REFLECTION_PROTO}
  DEPENDS ${REFLECTION_PROTO}
  COMMENT "Generating grpc.reflection.v1alpha stubs")
add_library(bicameral_reflection_proto STATIC
  ${REFLECTION_OUT}/reflection.pb.cc ${REFLECTION_OUT}/reflection.grpc.pb.cc)
target_link_libraries(bicameral_reflection_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(bicameral_reflection_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
