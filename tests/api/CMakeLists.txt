# proto <-> core translation and the chunk format (api/).
bicameral_test(NAME bicameral_api_test SOURCES convert_test.cpp chunk_face_test.cpp request_limits_test.cpp LIBS bicameral_api LABELS server)
