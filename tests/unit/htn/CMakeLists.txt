saphari_unit_test(htn
  SOURCES hddl_reader_test.cpp bad_input_test.cpp
  DEPENDS saphari::htn)

# The bad-input cases are found in their folder when the test runs, but CTest learns the test names only when the
# binary is built (gtest_discover_tests). Making the test's object depend on the folder's files, re-globbed at
# every build, rebuilds it and so rediscovers the tests whenever a case is added, removed or edited.
file(GLOB bad_hddl_inputs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bad-input/hddl/*)
set_property(SOURCE bad_input_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${bad_hddl_inputs})
