# The scripted world: the only module that includes OMPL (in src/ only; the headers hide it).
saphari_module(world
  SOURCES src/world.cpp src/reader.cpp src/geometry.cpp src/motion.cpp src/simulation.cpp
  DEPENDS saphari::core
  PRIVATE_DEPENDS fmt::fmt saphari::ompl)
