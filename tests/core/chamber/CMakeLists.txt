bicameral_test(NAME bicameral_chamber_test
  SOURCES chamber_robustness_test.cpp local_chambers_test.cpp quad_chambers_test.cpp
          chamber_clearance_test.cpp residual_domains_test.cpp grow_chambers_test.cpp tidy_clusters_test.cpp
          chamber_template_test.cpp lattice_patterns_test.cpp row_patterns_test.cpp polar_patterns_test.cpp
          lay_chambers_test.cpp face_chambers_test.cpp
          layered_boundary_chambers_test.cpp transition_rows_test.cpp
  LIBS bicameral_chamber bicameral_pipeline bicameral_io)
