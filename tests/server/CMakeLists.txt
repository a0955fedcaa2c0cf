bicameral_test(NAME bicameral_server_test SOURCES admission_test.cpp listen_address_test.cpp parse_request_test.cpp
  LIBS bicameral_service LABELS server)
