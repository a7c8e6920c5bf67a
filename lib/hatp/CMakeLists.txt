saphari_module(hatp
  SOURCES src/planner.cpp src/search_space.cpp src/depth_first.cpp src/best_first.cpp src/lifted_search.cpp
          src/portfolio.cpp src/command.cpp src/ltm_export.cpp src/progress.cpp
          src/world_export.cpp
  DEPENDS saphari::core saphari::htn saphari::vocabulary saphari::plan
  PRIVATE_DEPENDS fmt::fmt)
