# The one mapping between a domain's atoms and the working-memory variables (issue 21): used by hatp-plan's
# --emit-ltm and --emit-world, the executive's replanning and the world's domain actions.
saphari_module(vocabulary
  SOURCES src/vocabulary.cpp
  DEPENDS saphari::core saphari::htn
  PRIVATE_DEPENDS fmt::fmt)
