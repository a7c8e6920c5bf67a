saphari_module(plan
  SOURCES src/writer.cpp src/reader.cpp src/state.cpp src/validator.cpp
  DEPENDS saphari::core saphari::htn
  PRIVATE_DEPENDS fmt::fmt nlohmann_json::nlohmann_json)
