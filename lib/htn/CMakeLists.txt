saphari_module(htn
  SOURCES src/sexpr.cpp src/hddl_reader.cpp src/model.cpp src/expression.cpp src/grounding.cpp src/factoring.cpp src/beliefs.cpp
  DEPENDS saphari::core
  PRIVATE_DEPENDS fmt::fmt)
