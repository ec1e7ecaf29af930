# SPDX-License-Identifier: BSD-3-Clause
# twinmcs_add_component(NAME SOURCES file... [PUBLIC_DEPS dep...] [PRIVATE_DEPS dep...])
# Each component (model, io, collision, state_spaces, ...) is a static, position-independent library
# twinmcs_<NAME>; the installed shared library twinmcs is all of them together. Linking components to
# each other only along the one-way flow of docs/architecture.md keeps the layering honest: a component
# cannot include from a component it does not link.
function(twinmcs_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target twinmcs_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/state_spaces/include>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY TWINMCS_COMPONENTS ${target})
endfunction()
