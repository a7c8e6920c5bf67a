saphari_unit_test(world
  SOURCES reader_test.cpp geometry_test.cpp motion_test.cpp scenario_test.cpp simulation_test.cpp
    perspective_test.cpp
  DEPENDS saphari::world)
