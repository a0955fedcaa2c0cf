# The CLI's own parsing (client/cli).
bicameral_test(NAME bicameral_client_test SOURCES local_spec_test.cpp LIBS bicameral_client)
