saphari_unit_test(wm
  SOURCES releaser_test.cpp oracle_test.cpp executive_test.cpp domain_actions_test.cpp parameters_test.cpp
          world_export_test.cpp
  DEPENDS saphari::wm saphari::world saphari::trace saphari::hatp)
