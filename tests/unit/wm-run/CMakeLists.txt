# wm-run as a user runs it: exit statuses, diagnostics on stderr, traces written or not.
saphari_unit_test(wm_run_cli SOURCES wm_run_cli_test.cpp DEPENDS saphari::core)
target_compile_definitions(wm_run_cli_test PRIVATE WM_RUN_EXECUTABLE="$<TARGET_FILE:wm-run>"
                                                   TRACE_REPLAY_EXECUTABLE="$<TARGET_FILE:trace-replay>")
add_dependencies(wm_run_cli_test wm-run trace-replay)
