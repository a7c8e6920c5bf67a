saphari_module(wm
  SOURCES src/releaser.cpp
  DEPENDS saphari::core saphari::ltm
  PRIVATE_DEPENDS fmt::fmt)
