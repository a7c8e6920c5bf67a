cmake_minimum_required(VERSION 3.25)
project(saphari VERSION 0.1.0 LANGUAGES CXX)

# Build options. CI turns warnings into errors and runs a second, sanitized build.
option(SAPHARI_WERROR "Treat compiler warnings as errors" OFF)
option(SAPHARI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAPHARI_BUILD_TESTS "Build the test suite" ON)
option(SAPHARI_BUILD_BENCH "Build the benchmarks" ON)
option(SAPHARI_MIMALLOC "Allocate with mimalloc (off in sanitized builds, whose allocator checks every block)" ON)
option(SAPHARI_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; instruments every saphari library)" OFF)
if(SAPHARI_SANITIZE OR SAPHARI_FUZZ)
  set(SAPHARI_MIMALLOC OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(SaphariDependencies)
include(SaphariModule)

add_subdirectory(lib)
add_subdirectory(apps)

# `cmake --install BUILD --prefix P`: the four tools in P/bin (apps/), the manual pages in P/share/man,
# each in the section its suffix names, so that `MANPATH=P/share/man man hatp-plan` finds what --help points at.
set(SAPHARI_MAN_PAGES dialogue-solve.1 hatp-plan.1 trace-replay.1 wm-run.1 saphari-formats.5)
foreach(page IN LISTS SAPHARI_MAN_PAGES)
  string(REGEX REPLACE "^.*[.]([1-9])$" "\\1" section "${page}")
  install(FILES man/${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
endforeach()

if(SAPHARI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAPHARI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SAPHARI_FUZZ)
  add_subdirectory(fuzz)
endif()
