# libFuzzer targets, one per input reader (SAPHARI_FUZZ; scripts/fuzz.sh builds and runs them).
#
# The saphari libraries get coverage instrumentation without libFuzzer's main (fuzzer-no-link) and ASan/UBSan,
# so that a finding deep in a reader surfaces where it happens; each target links libFuzzer's main. Third-party
# libraries (fmt, SWI-Prolog, OMPL) are the system's, uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SAPHARI_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
  SAPHARI_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SAPHARI_HAVE_LIBFUZZER)
  message(FATAL_ERROR "SAPHARI_FUZZ: clang cannot link -fsanitize=fuzzer (is libclang_rt.fuzzer-x86_64.a installed?)")
endif()

# Recoverable UBSan findings would scroll by unnoticed: every one aborts, so libFuzzer keeps its input.
target_compile_options(saphari_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                     -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(saphari_build_flags INTERFACE -fsanitize=address,undefined)

# saphari_fuzz_target(NAME DEPENDS ...): fuzz/NAME_fuzz.cpp as the executable NAME_fuzz.
add_custom_target(saphari_fuzz_targets)
function(saphari_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_DEPENDS} saphari_build_flags)
  target_include_directories(${name}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzz PRIVATE SAPHARI_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(saphari_fuzz_targets ${name}_fuzz)
endfunction()

saphari_fuzz_target(hddl_domain DEPENDS saphari::htn)
saphari_fuzz_target(hddl_problem DEPENDS saphari::htn saphari::core)
saphari_fuzz_target(plan DEPENDS saphari::plan)
saphari_fuzz_target(world DEPENDS saphari::world)
saphari_fuzz_target(ltm DEPENDS saphari::ltm)
saphari_fuzz_target(ltm_term DEPENDS saphari::ltm)
saphari_fuzz_target(cassandra DEPENDS saphari::pomdp)
saphari_fuzz_target(policy DEPENDS saphari::pomdp)
saphari_fuzz_target(dialogue DEPENDS saphari::dialogue saphari::htn)
saphari_fuzz_target(dialogue_task DEPENDS saphari::dialogue)
saphari_fuzz_target(trace DEPENDS saphari::trace)
saphari_fuzz_target(file_header DEPENDS saphari::core)
