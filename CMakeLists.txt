cmake_minimum_required(VERSION 3.25)
project(saphari VERSION 0.1.0 LANGUAGES CXX)

# Build options. CI turns warnings into errors and runs a second, sanitized build.
option(SAPHARI_WERROR "Treat compiler warnings as errors" OFF)
option(SAPHARI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAPHARI_BUILD_TESTS "Build the test suite" ON)
option(SAPHARI_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SaphariDependencies)
include(SaphariModule)

add_subdirectory(lib)
add_subdirectory(apps)

if(SAPHARI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAPHARI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
