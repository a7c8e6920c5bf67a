# hddl-suite: runs hatp-plan on every IPC HDDL benchmark and prints a table per domain (see bench/README.md).
# It links only fmt and CLI11: the planner runs as a child process. It knows the source tree so that its default
# benchmarks folder is ../shared/benchmarks/hddl from the repository root, wherever it is started.
saphari_app(hddl-suite SOURCES hddl_suite.cpp DEPENDS fmt::fmt CLI11::CLI11)
target_compile_definitions(hddl-suite PRIVATE SAPHARI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The suite runs the hatp-plan built beside it, so building the suite builds the planner.
add_dependencies(hddl-suite hatp-plan)

# wm-executive: trial times of the multiple-plans experiment and the executive's cycles per second with 10,000
# behaviours in the WM.
saphari_app(wm-executive SOURCES wm_executive.cpp DEPENDS saphari::wm fmt::fmt CLI11::CLI11)
target_compile_definitions(wm-executive PRIVATE SAPHARI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# pomdp-solver: the solver's bounds at b0 after 10 s and 60 s on Hallway and RockSample_5_5, and the time to the
# reference values of the benchmarks README.
saphari_app(pomdp-solver SOURCES pomdp_solver.cpp DEPENDS saphari::pomdp fmt::fmt CLI11::CLI11)
target_compile_definitions(pomdp-solver PRIVATE SAPHARI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Each bench program runs once at a tiny size in CTest (label bench-smoke), so that none can stop working unseen:
# `wm-executive --behaviours 10000` once ended in `terminate called` and nobody knew. Seconds, not figures: the
# numbers of a smoke run mean nothing.
if(SAPHARI_BUILD_TESTS)
  add_test(NAME bench-smoke/wm-executive
           COMMAND wm-executive --trials 2 --behaviours 200 --seconds 1)
  add_test(NAME bench-smoke/pomdp-solver
           COMMAND pomdp-solver --benchmarks ${PROJECT_SOURCE_DIR}/tests/data/pomdp --models tiger.pomdp
                   --seconds 0.2)
  # A benchmarks folder of one domain folder with one problem, laid out as ../shared/benchmarks/hddl is.
  set(smoke_hddl ${CMAKE_CURRENT_BINARY_DIR}/smoke-hddl)
  file(COPY ${PROJECT_SOURCE_DIR}/domains/transport-mini/domain.hddl DESTINATION ${smoke_hddl}/transport-mini)
  file(COPY ${PROJECT_SOURCE_DIR}/problems/transport-mini/p01.hddl DESTINATION ${smoke_hddl}/transport-mini)
  add_test(NAME bench-smoke/hddl-suite COMMAND hddl-suite --benchmarks ${smoke_hddl} --timeout 20)
  set_tests_properties(bench-smoke/wm-executive bench-smoke/pomdp-solver bench-smoke/hddl-suite
                       PROPERTIES LABELS bench-smoke TIMEOUT 120)
endif()
