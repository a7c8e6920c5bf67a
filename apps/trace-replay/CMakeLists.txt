saphari_app(trace-replay SOURCES main.cpp DEPENDS saphari::trace saphari_usage)
