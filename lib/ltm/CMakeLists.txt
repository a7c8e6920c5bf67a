saphari_module(ltm
  SOURCES src/term.cpp src/memory.cpp src/prolog_source.cpp
  DEPENDS saphari::core
  PRIVATE_DEPENDS fmt::fmt swipl::libswipl)
# PL_initialise needs argv[0] to find SWI-Prolog's home (its boot file and libraries).
target_compile_definitions(saphari_ltm PRIVATE SAPHARI_SWIPL_EXECUTABLE="${SWIPL_EXECUTABLE}")
