bicameral_test(NAME bicameral_sizing_test
  SOURCES
    combined_size_test.cpp
    edge_size_law_test.cpp
    hshock_test.cpp
    place_nodes_test.cpp
    polyline_test.cpp
    chamber_layers_test.cpp
    geometric_sizes_test.cpp
    source_size_field_test.cpp
  LIBS bicameral_sizing bicameral_topology bicameral_io
)
