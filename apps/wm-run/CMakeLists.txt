saphari_app(wm-run SOURCES main.cpp DEPENDS saphari::wm CLI11::CLI11)
