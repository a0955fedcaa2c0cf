bicameral_test(NAME bicameral_pipeline_test
  SOURCES mesh_surface_test.cpp face_job_test.cpp face_loops_test.cpp face_fingerprint_test.cpp
  face_checks_test.cpp face_pieces_test.cpp mesh_face_cancel_test.cpp face_groups_test.cpp
  LIBS bicameral_pipeline bicameral_io)
