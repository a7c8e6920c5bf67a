saphari_unit_test(ltm
  SOURCES term_test.cpp memory_test.cpp
  DEPENDS saphari::ltm)
