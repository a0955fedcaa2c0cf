bicameral_test(NAME bicameral_topology_test SOURCES build_topology_test.cpp triangle_adjacency_test.cpp
  face_regions_test.cpp
  LIBS bicameral_topology bicameral_io)
