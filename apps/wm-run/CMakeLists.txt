saphari_app(wm-run SOURCES main.cpp DEPENDS saphari::wm saphari_usage)
