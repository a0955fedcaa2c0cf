bicameral_test(NAME bicameral_chamber_test
  SOURCES chamber_robustness_test.cpp layered_boundary_chambers_test.cpp local_chambers_test.cpp
          quad_chambers_test.cpp
  LIBS bicameral_chamber bicameral_pipeline bicameral_io)
