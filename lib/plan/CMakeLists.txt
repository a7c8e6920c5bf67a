saphari_module(plan
  SOURCES src/writer.cpp src/reader.cpp src/state.cpp src/validator.cpp src/beliefs.cpp src/streams.cpp
  DEPENDS saphari::core saphari::htn
  PRIVATE_DEPENDS fmt::fmt nlohmann_json::nlohmann_json)
