# Runs wm-run on the golden trace's inputs and diffs the trace with the golden one (a unified diff on failure).
# -DEXECUTIVE= -DSOURCE= -DFLAGS= (';'-separated, paths relative to SOURCE) -DEXPECTED= -DACTUAL=
get_filename_component(actual_dir ${ACTUAL} DIRECTORY)
file(MAKE_DIRECTORY ${actual_dir})
execute_process(COMMAND ${EXECUTIVE} ${FLAGS} -q -o ${ACTUAL} WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "wm-run exited ${status}")
endif()
execute_process(COMMAND diff -u ${EXPECTED} ${ACTUAL} RESULT_VARIABLE differs OUTPUT_VARIABLE diff_text)
if(NOT differs EQUAL 0)
  string(SUBSTRING "${diff_text}" 0 4000 diff_head)
  message(FATAL_ERROR "the trace differs from ${EXPECTED} (scripts/regenerate-golden.sh rewrites it):\n${diff_head}")
endif()
