bicameral_test(NAME bicameral_server_test SOURCES chunk_face_test.cpp admission_test.cpp
  LIBS bicameral_service LABELS server)
