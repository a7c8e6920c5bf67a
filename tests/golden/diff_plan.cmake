# Runs hatp-plan on one golden entry and diffs its output with the golden file (a unified diff on failure).
# -DPLANNER= -DSOURCE= -DDOMAIN= -DPROBLEM= -DFLAGS= (';'-separated) -DEXPECTED= -DACTUAL=
get_filename_component(actual_dir ${ACTUAL} DIRECTORY)
file(MAKE_DIRECTORY ${actual_dir})
execute_process(COMMAND ${PLANNER} ${SOURCE}/${DOMAIN} ${SOURCE}/${PROBLEM} ${FLAGS} -q -o ${ACTUAL}
                WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "hatp-plan exited ${status}")
endif()
execute_process(COMMAND diff -u ${EXPECTED} ${ACTUAL} RESULT_VARIABLE differs OUTPUT_VARIABLE diff_text)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR "the plan differs from ${EXPECTED} (scripts/regenerate-golden.sh rewrites it):\n${diff_text}")
endif()
