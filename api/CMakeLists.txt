# The wire and the core meet here only: proto <-> core translation, the chunk
# format of large faces, PEM files. Shared by the server and the clients.
add_library(bicameral_api STATIC convert.cc chunk_face.cc pem.cc request_limits.cc)
target_include_directories(bicameral_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bicameral_api PUBLIC bicameral_proto bicameral_pipeline bicameral_io bicameral_validate gRPC::grpc++ absl::str_format)
