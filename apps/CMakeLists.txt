# The command-line conventions every tool shares (number checks, one-line usage errors): apps/common.
add_library(saphari_usage STATIC common/usage.cpp)
target_include_directories(saphari_usage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(saphari_usage PUBLIC CLI11::CLI11 saphari::core PRIVATE fmt::fmt saphari_build_flags)

foreach(app hatp-plan dialogue-solve trace-replay wm-run)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
    add_subdirectory(${app})
  endif()
endforeach()

# `cmake --install`: the four tools in CMAKE_INSTALL_BINDIR (bench/ builds tools of its own that stay in the tree).
install(TARGETS hatp-plan wm-run dialogue-solve trace-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
