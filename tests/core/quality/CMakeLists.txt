bicameral_test(NAME bicameral_quality_test
  SOURCES
    histogram_test.cpp
    quantile_sketch_test.cpp
    triangle_metrics_test.cpp
    quad_metrics_test.cpp
    measure_quality_test.cpp
    merge_quality_test.cpp
    quality_json_test.cpp
  LIBS bicameral_quality
)
