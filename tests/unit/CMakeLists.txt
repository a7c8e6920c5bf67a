# One folder per module, each with its own CMakeLists.txt calling saphari_unit_test().
foreach(module core htn plan hatp apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(world)
add_subdirectory(ltm)
add_subdirectory(wm)
