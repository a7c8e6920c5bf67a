saphari_unit_test(wm
  SOURCES releaser_test.cpp
  DEPENDS saphari::wm)
