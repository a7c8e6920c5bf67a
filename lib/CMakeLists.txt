# Modules in dependency order: each may use only the ones above it.
foreach(module core htn plan hatp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(world)
add_subdirectory(ltm)
add_subdirectory(wm)
