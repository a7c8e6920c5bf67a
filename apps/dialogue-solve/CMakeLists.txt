saphari_app(dialogue-solve SOURCES main.cpp DEPENDS saphari::dialogue saphari::core saphari_usage)
