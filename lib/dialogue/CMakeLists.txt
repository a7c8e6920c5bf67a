# Dialogue graphs (TOML) compiled into a restarting POMDP, and what its actions and observations mean; the dialogue
# manager that acts on a policy; the dialogue-solve command.
saphari_module(dialogue
  SOURCES src/task.cpp src/reader.cpp src/manager.cpp src/command.cpp
  DEPENDS saphari::core saphari::pomdp
  PRIVATE_DEPENDS saphari::htn fmt::fmt)
