saphari_app(trace-replay SOURCES main.cpp DEPENDS saphari::trace CLI11::CLI11)
