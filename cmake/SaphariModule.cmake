# Warnings and sanitizers shared by every saphari target.
add_library(saphari_build_flags INTERFACE)
target_compile_options(saphari_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                     -Wno-sign-conversion -Wnon-virtual-dtor)
if(SAPHARI_WERROR)
  target_compile_options(saphari_build_flags INTERFACE -Werror)
endif()
if(SAPHARI_SANITIZE)
  target_compile_options(saphari_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                       -fno-sanitize-recover=undefined)
  target_link_options(saphari_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# saphari_module(NAME SOURCES ... DEPENDS ...): the static library saphari::NAME from lib/NAME.
# Only lib/NAME/include is public, so a module cannot reach into another one's src/.
function(saphari_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(saphari_${name} STATIC ${ARG_SOURCES})
  add_library(saphari::${name} ALIAS saphari_${name})
  target_include_directories(saphari_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(saphari_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS} saphari_build_flags)
endfunction()

# saphari_app(NAME SOURCES ... DEPENDS ...): an executable of apps/.
function(saphari_app name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} saphari_build_flags)
endfunction()
