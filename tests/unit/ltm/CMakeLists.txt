saphari_unit_test(ltm
  SOURCES term_test.cpp memory_test.cpp bad_input_test.cpp
  DEPENDS saphari::ltm)

# As for tests/bad-input/hddl (tests/unit/htn/CMakeLists.txt): a case added, removed or edited rebuilds the test,
# which rediscovers the cases.
file(GLOB bad_ltm_inputs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bad-input/ltm/*)
set_property(SOURCE bad_input_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${bad_ltm_inputs})
