# SPDX-License-Identifier: BSD-3-Clause
# Precompiled headers (TWINMCS_PRECOMPILED_HEADERS, on by default): OMPL's and Eigen's headers take most of the
# time of compiling one of our files (about 4 of 5 s for a planner's), so they are compiled once per kind of
# target and reused: twinmcs_pch for the components' objects, twinmcs_test_pch for the tests (which define
# BOOST_TEST_DYN_LINK and are compiled at -O1: their own code is checks, the work is in the libraries).
# twinmcs_pch is position-independent like the components' objects, twinmcs_test_pch has the executables' default,
# so the flags of every target that reuses one match the flags it was made with (GCC ignores a header made
# with other flags, with a warning).
# The fuzzing build (TWINMCS_FUZZ) instruments its components with flags of their own, which a shared header
# would not match: it goes without.
if(TWINMCS_FUZZ)
  set(twinmcs_pch_default OFF)
else()
  set(twinmcs_pch_default ON)
endif()
option(TWINMCS_PRECOMPILED_HEADERS "Precompile OMPL's and Eigen's headers once and reuse them" ${twinmcs_pch_default})

set(TWINMCS_PRECOMPILED
  <algorithm> <cmath> <functional> <map> <memory> <string> <vector>
  <Eigen/Core>
  <ompl/base/Planner.h> <ompl/base/ProblemDefinition.h> <ompl/base/ScopedState.h>
  <ompl/base/SpaceInformation.h> <ompl/geometric/PathGeometric.h>)

function(twinmcs_make_pch name)
  cmake_parse_arguments(ARG "PIC" "" "OPTIONS;DEFINITIONS" ${ARGN})
  add_library(${name} OBJECT ${PROJECT_SOURCE_DIR}/cmake/Precompiled.cpp)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ${ARG_PIC})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_compile_options(${name} PRIVATE -Wall -Wextra ${ARG_OPTIONS})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_link_libraries(${name} PRIVATE ompl::ompl Eigen3::Eigen)
  target_precompile_headers(${name} PRIVATE ${TWINMCS_PRECOMPILED})
endfunction()

if(TWINMCS_PRECOMPILED_HEADERS)
  twinmcs_make_pch(twinmcs_pch PIC)
  twinmcs_make_pch(twinmcs_test_pch OPTIONS -O1 DEFINITIONS BOOST_TEST_DYN_LINK)
endif()

# twinmcs_use_pch(TARGET PCH): TARGET reuses the precompiled headers of PCH (when they are on); it must see
# OMPL's and Eigen's headers (link a twinmcs component).
function(twinmcs_use_pch target pch)
  if(TWINMCS_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM ${pch})
  endif()
endfunction()
