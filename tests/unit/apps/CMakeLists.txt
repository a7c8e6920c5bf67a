# The executables as a user runs them: exit statuses, diagnostics on stderr, files written or not.
saphari_unit_test(apps SOURCES hatp_plan_cli_test.cpp dialogue_solve_cli_test.cpp usage_cli_test.cpp stop_signal_test.cpp
                        man_page_rendering_test.cpp
                  DEPENDS saphari::core)
target_compile_definitions(apps_test PRIVATE HATP_PLAN_EXECUTABLE="$<TARGET_FILE:hatp-plan>"
                                             DIALOGUE_SOLVE_EXECUTABLE="$<TARGET_FILE:dialogue-solve>"
                                             WM_RUN_EXECUTABLE="$<TARGET_FILE:wm-run>"
                                             TRACE_REPLAY_EXECUTABLE="$<TARGET_FILE:trace-replay>")
add_dependencies(apps_test hatp-plan dialogue-solve wm-run trace-replay)

# `cmake --install` into a prefix of the build tree: the tools in bin, the manual pages where man finds them.
add_test(NAME install/tools-and-man-pages
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
                 -DSOURCE=${CMAKE_SOURCE_DIR} -DBINDIR=${CMAKE_INSTALL_BINDIR} -DMANDIR=${CMAKE_INSTALL_MANDIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)

# The examples of man/saphari-formats.5, read out of the page and run (the world reader and the executive's
# parameters linked for what the page lists of them).
saphari_unit_test(man_examples SOURCES man_examples_test.cpp DEPENDS saphari::wm saphari::world saphari::core)
target_compile_definitions(man_examples_test PRIVATE HATP_PLAN_EXECUTABLE="$<TARGET_FILE:hatp-plan>"
                                                     DIALOGUE_SOLVE_EXECUTABLE="$<TARGET_FILE:dialogue-solve>"
                                                     WM_RUN_EXECUTABLE="$<TARGET_FILE:wm-run>"
                                                     TRACE_REPLAY_EXECUTABLE="$<TARGET_FILE:trace-replay>")
add_dependencies(man_examples_test hatp-plan dialogue-solve wm-run trace-replay)
