saphari_module(behaviour
  SOURCES src/table.cpp
  DEPENDS saphari::core
  PRIVATE_DEPENDS fmt::fmt)
