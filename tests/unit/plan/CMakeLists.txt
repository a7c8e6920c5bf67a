saphari_unit_test(plan
  SOURCES writer_test.cpp reader_test.cpp validator_test.cpp streams_test.cpp
  DEPENDS saphari::plan)
