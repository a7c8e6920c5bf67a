saphari_unit_test(hatp
  SOURCES planner_test.cpp beliefs_test.cpp grounding_test.cpp benchmark_sample_test.cpp portfolio_test.cpp optimal_test.cpp social_rules_test.cpp ltm_export_test.cpp progress_test.cpp
          world_export_test.cpp
  DEPENDS saphari::hatp saphari::plan saphari::htn)
# portfolio_test checks the portfolio's memory rule on searches of its own: it reaches the module's private
# header.
target_include_directories(hatp_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/hatp/src)
