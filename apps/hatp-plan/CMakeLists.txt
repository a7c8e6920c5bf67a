saphari_app(hatp-plan SOURCES main.cpp DEPENDS saphari::hatp saphari_usage)
