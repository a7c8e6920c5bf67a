saphari_unit_test(hatp
  SOURCES planner_test.cpp grounding_test.cpp benchmark_sample_test.cpp
  DEPENDS saphari::hatp saphari::plan saphari::htn)
