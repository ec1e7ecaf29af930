# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(twinmcs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TWINMCS_BUILD_TESTS "Build the test suite" ON)
option(TWINMCS_BUILD_EXAMPLES "Build the examples" ON)
option(TWINMCS_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(TWINMCS_BUILD_PYTHON "Build the Python package twinmcs (pybind11)" ON)
option(TWINMCS_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only; see scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TwinmcsDependencies)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

include(TwinmcsPrecompiled)
include(TwinmcsComponent)
if(TWINMCS_BUILD_TESTS)
  # Before any subdirectory, so that examples/ can register its smoke tests too.
  include(CTest)
  include(TwinmcsTesting)
endif()
# Each component lists its own sources explicitly.
add_subdirectory(src/model)
add_subdirectory(src/files)
add_subdirectory(src/io)
add_subdirectory(src/collision)
add_subdirectory(src/guide)
add_subdirectory(state_spaces)
add_subdirectory(src/optimizers)
add_subdirectory(src/validity)
add_subdirectory(src/metrics)
add_subdirectory(src/planners)
add_subdirectory(src/render)
add_subdirectory(src/bench)
add_subdirectory(src/worlds)

# The installed library: every component's objects in one shared library.
add_library(twinmcs SHARED src/Library.cpp)
add_library(twinmcs::twinmcs ALIAS twinmcs)
get_property(TWINMCS_COMPONENT_TARGETS GLOBAL PROPERTY TWINMCS_COMPONENTS)
target_compile_features(twinmcs PUBLIC cxx_std_17)
target_include_directories(twinmcs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/state_spaces/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(twinmcs
  PUBLIC ompl::ompl fcl Eigen3::Eigen
  PRIVATE ${TWINMCS_COMPONENT_TARGETS})
set_target_properties(twinmcs PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

add_subdirectory(src/cli)
add_subdirectory(tools)
if(TWINMCS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(docs)
add_subdirectory(schemas)

include(TwinmcsInstall)

if(TWINMCS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TWINMCS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TWINMCS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TWINMCS_FUZZ)
  add_subdirectory(fuzz)
endif()
