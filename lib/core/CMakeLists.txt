configure_file(saphari_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/saphari_version.hpp @ONLY)
saphari_module(core
  SOURCES src/diagnostic.cpp src/atomic_file.cpp src/interner.cpp src/file_header.cpp src/budget.cpp
  DEPENDS fmt::fmt)
target_include_directories(saphari_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
