# The layers of src/ as CMake targets (docs/architecture.md, "Layers"). Each folder of src/ is one
# library, footbench_<folder>, that may include its own headers and those of the folders it declares
# and of what they declare, transitively; any other include of a project header fails to compile.
#
# How: the project's includes are written "folder/file.hpp" relative to src/. A layer is compiled
# without src/ on its include path; instead it gets ${CMAKE_BINARY_DIR}/layers/<folder>/, which
# holds one symbolic link per folder it may include (itself and its transitive dependencies), each
# pointing to src/<that folder>. An include of an undeclared folder finds no such directory.
#
# footbench_layer(<folder> [<dependency folder> ...]): declare a layer. The dependencies must have
# been declared before it (so the list is written lowest first and cannot form a cycle).
# footbench_layer_libraries(<folder> [PUBLIC <target> ...] [PRIVATE <target> ...]): the third-party
# libraries the folder includes; PUBLIC when one of its headers includes them.

set(FOOTBENCH_LAYERS "")
set(FOOTBENCH_LAYER_ROOT ${CMAKE_BINARY_DIR}/layers)

# The folders <folder> may include: itself and the transitive closure of its dependencies.
function(footbench_layer_closure folder out)
  set(closure ${folder})
  foreach(dep IN LISTS FOOTBENCH_LAYER_${folder}_DEPS)
    list(APPEND closure ${FOOTBENCH_LAYER_${dep}_CLOSURE})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  list(SORT closure)
  set(${out} ${closure} PARENT_SCOPE)
endfunction()

# Writes ${FOOTBENCH_LAYER_ROOT}/<folder>/ with exactly the links of <folder>'s closure (stale
# links of a dependency removed since are deleted; existing ones are kept, so nothing recompiles).
function(footbench_write_layer_dir folder closure)
  set(dir ${FOOTBENCH_LAYER_ROOT}/${folder})
  file(MAKE_DIRECTORY ${dir})
  file(GLOB present RELATIVE ${dir} ${dir}/*)
  foreach(entry IN LISTS present)
    if(NOT entry IN_LIST closure)
      file(REMOVE ${dir}/${entry})
    endif()
  endforeach()
  foreach(dep IN LISTS closure)
    set(target "")
    if(IS_SYMLINK ${dir}/${dep})
      file(READ_SYMLINK ${dir}/${dep} target)
    endif()
    if(NOT target STREQUAL "${CMAKE_SOURCE_DIR}/src/${dep}")
      file(REMOVE ${dir}/${dep})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${dep} ${dir}/${dep} SYMBOLIC)
    endif()
  endforeach()
endfunction()

# Compile <target> in the context of layer <folder>: its include directory (not src/) and its
# libraries' usage requirements.
function(footbench_in_layer target folder)
  target_include_directories(${target} PRIVATE ${FOOTBENCH_LAYER_ROOT}/${folder})
  target_link_libraries(${target} PRIVATE footbench_${folder})
endfunction()

macro(footbench_layer folder)
  set(_deps ${ARGN})
  foreach(_dep IN LISTS _deps)
    if(NOT _dep IN_LIST FOOTBENCH_LAYERS)
      message(FATAL_ERROR "layer ${folder}: its dependency ${_dep} must be declared above it "
                          "(footbench_layer lines are written lowest first)")
    endif()
  endforeach()
  if(NOT IS_DIRECTORY ${CMAKE_SOURCE_DIR}/src/${folder})
    message(FATAL_ERROR "layer ${folder}: there is no folder src/${folder}")
  endif()
  set(FOOTBENCH_LAYER_${folder}_DEPS ${_deps})
  footbench_layer_closure(${folder} FOOTBENCH_LAYER_${folder}_CLOSURE)
  footbench_write_layer_dir(${folder} "${FOOTBENCH_LAYER_${folder}_CLOSURE}")
  list(APPEND FOOTBENCH_LAYERS ${folder})
  _footbench_add_layer_target(${folder})
endmacro()

function(_footbench_add_layer_target folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${folder}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/src/cli/main\\.cpp$")
  # The generated git revision belongs to the folder that declares git_revision().
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${folder}/git_revision.hpp)
    list(APPEND sources ${FOOTBENCH_GIT_REVISION_CPP})
    set(FOOTBENCH_GIT_REVISION_LAYER ${folder} PARENT_SCOPE)
  endif()
  set(lib footbench_${folder})
  if(sources)
    add_library(${lib} STATIC ${sources})
    target_include_directories(${lib} PRIVATE ${FOOTBENCH_LAYER_ROOT}/${folder})
    target_compile_options(${lib} PRIVATE ${FOOTBENCH_WARNINGS})
    target_compile_definitions(${lib} PRIVATE FOOTBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    foreach(dep IN LISTS FOOTBENCH_LAYER_${folder}_DEPS)
      target_link_libraries(${lib} PUBLIC footbench_${dep})
    endforeach()
    if(${FOOTBENCH_GIT_REVISION_CPP} IN_LIST sources)
      add_dependencies(${lib} footbench_git_revision)
    endif()
  else()
    add_library(${lib} INTERFACE)  # headers only
    foreach(dep IN LISTS FOOTBENCH_LAYER_${folder}_DEPS)
      target_link_libraries(${lib} INTERFACE footbench_${dep})
    endforeach()
  endif()
  _footbench_add_header_check(${folder})
endfunction()

# footbench_<folder>_headers: one generated file including every header of the folder, compiled in
# the folder's layer with its PUBLIC libraries only. So a header's includes are checked even when
# no file of its folder includes it (and in a folder of headers only), and a third-party library
# one of its headers includes must be PUBLIC. A few seconds per folder; part of every build.
function(_footbench_add_header_check folder)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/src
       ${CMAKE_SOURCE_DIR}/src/${folder}/*.hpp)
  set(text "// Generated by cmake/layers.cmake: every header of src/${folder}/, compiled in its layer.\n")
  foreach(h IN LISTS headers)
    string(APPEND text "#include \"${h}\"\n")
  endforeach()
  set(file ${FOOTBENCH_LAYER_ROOT}/${folder}_headers.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "${text}")
  add_library(footbench_${folder}_headers OBJECT ${file})
  target_compile_options(footbench_${folder}_headers PRIVATE ${FOOTBENCH_WARNINGS})
  footbench_in_layer(footbench_${folder}_headers ${folder})
endfunction()

function(footbench_layer_libraries folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PUBLIC;PRIVATE")
  get_target_property(type footbench_${folder} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    if(arg_PRIVATE)
      message(FATAL_ERROR "layer ${folder} has headers only: its libraries are PUBLIC")
    endif()
    target_link_libraries(footbench_${folder} INTERFACE ${arg_PUBLIC})
  else()
    target_link_libraries(footbench_${folder} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  endif()
endfunction()
