# wm-run as a user runs it: exit statuses, diagnostics on stderr, traces written or not.
saphari_unit_test(wm_run_cli SOURCES wm_run_cli_test.cpp DEPENDS saphari::core)
target_compile_definitions(wm_run_cli_test PRIVATE WM_RUN_EXECUTABLE="$<TARGET_FILE:wm-run>"
                                                   TRACE_REPLAY_EXECUTABLE="$<TARGET_FILE:trace-replay>")
add_dependencies(wm_run_cli_test wm-run trace-replay)

# A new user's own task from HDDL to a checked run, through the three tools (issue 21).
saphari_unit_test(new_user SOURCES new_user_test.cpp DEPENDS saphari::core)
target_compile_definitions(new_user_test PRIVATE HATP_PLAN_EXECUTABLE="$<TARGET_FILE:hatp-plan>"
                                                 WM_RUN_EXECUTABLE="$<TARGET_FILE:wm-run>"
                                                 TRACE_REPLAY_EXECUTABLE="$<TARGET_FILE:trace-replay>")
add_dependencies(new_user_test hatp-plan wm-run trace-replay)
