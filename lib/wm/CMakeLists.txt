saphari_module(wm
  SOURCES src/releaser.cpp src/check.cpp src/domain_actions.cpp src/parameters.cpp src/oracle.cpp src/executive.cpp src/terms.cpp src/arguments.cpp src/scenario.cpp src/command.cpp
  DEPENDS saphari::core saphari::behaviour saphari::htn saphari::vocabulary saphari::hatp saphari::ltm saphari::plan saphari::world saphari::trace saphari::dialogue saphari::pomdp
  PRIVATE_DEPENDS fmt::fmt)
