saphari_module(trace
  SOURCES src/events.cpp src/writer.cpp src/reader.cpp src/canonical.cpp src/metrics.cpp src/check.cpp src/summary.cpp
    src/summary_json.cpp src/tree.cpp src/diff.cpp src/plot.cpp src/replay.cpp src/command.cpp
  DEPENDS saphari::core saphari::plot
  PRIVATE_DEPENDS saphari::behaviour fmt::fmt nlohmann_json::nlohmann_json)
