# SPDX-License-Identifier: BSD-3-Clause
# twinmcs_add_component(NAME SOURCES file... [PUBLIC_DEPS dep...] [PRIVATE_DEPS dep...])
#
# Each component (model, io, collision, state_spaces, ...) is compiled once, as the object library
# twinmcs_<NAME>_objects, and offered two ways:
# - the static library twinmcs_<NAME>, which links the static libraries of the components it depends on;
#   tests link these, so a component's tests build without the components above it;
# - the installed shared library twinmcs, which is the objects of every component together.
# A component links only the components it lists, so a wrong-way call of docs/architecture.md's one-way flow
# does not link; its includes are not restricted yet (every component sees include/). Component dependencies
# are named twinmcs_<other>.
function(twinmcs_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target twinmcs_${name})
  set(component_deps "")
  set(external_deps "")
  foreach(dep IN LISTS ARG_PUBLIC_DEPS)
    if(dep MATCHES "^twinmcs_")
      list(APPEND component_deps ${dep})
    else()
      list(APPEND external_deps ${dep})
    endif()
  endforeach()
  list(TRANSFORM component_deps APPEND _objects OUTPUT_VARIABLE component_object_deps)

  add_library(${target}_objects OBJECT ${ARG_SOURCES})
  set_target_properties(${target}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target}_objects PUBLIC cxx_std_17)
  target_compile_options(${target}_objects PRIVATE -Wall -Wextra)
  twinmcs_use_pch(${target}_objects twinmcs_pch)
  target_include_directories(${target}_objects PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/state_spaces/include>)
  target_link_libraries(${target}_objects PUBLIC ${external_deps} ${component_object_deps}
    PRIVATE ${ARG_PRIVATE_DEPS})

  add_library(${target} STATIC)
  target_link_libraries(${target} PUBLIC ${target}_objects ${component_deps})
  set_property(GLOBAL APPEND PROPERTY TWINMCS_COMPONENTS ${target}_objects)
endfunction()
