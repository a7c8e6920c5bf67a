configure_file(saphari_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/saphari_version.hpp @ONLY)
saphari_module(core
  SOURCES src/diagnostic.cpp src/atomic_file.cpp src/interner.cpp src/file_header.cpp src/budget.cpp src/memory.cpp src/sha256.cpp
          src/toml_table.cpp
  DEPENDS fmt::fmt
  PRIVATE_DEPENDS tomlplusplus::tomlplusplus)
target_include_directories(saphari_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# mimalloc replaces malloc in every executable that links saphari::core (see saphari/core/memory.hpp).
if(SAPHARI_MIMALLOC)
  target_link_libraries(saphari_core PRIVATE mimalloc)
  target_compile_definitions(saphari_core PRIVATE SAPHARI_USE_MIMALLOC)
endif()
