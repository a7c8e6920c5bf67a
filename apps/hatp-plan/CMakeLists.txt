saphari_app(hatp-plan SOURCES main.cpp DEPENDS saphari::hatp CLI11::CLI11)
