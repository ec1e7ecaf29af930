# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (top-level option TWINMCS_FUZZ; scripts/fuzz.sh configures, builds and runs them). They
# need clang++. Every component is compiled with libFuzzer's coverage instrumentation and the same
# sanitizers as the targets, so only build the targets themselves (cmake --build DIR --target fuzz_...):
# that compiles just the components they link.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TWINMCS_FUZZ needs clang++ (libFuzzer); this build uses ${CMAKE_CXX_COMPILER_ID} "
                      "${CMAKE_CXX_COMPILER}: configure a separate build directory with CC=clang CXX=clang++")
endif()

set(TWINMCS_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
get_property(TWINMCS_FUZZ_COMPONENTS GLOBAL PROPERTY TWINMCS_COMPONENTS)
foreach(component IN LISTS TWINMCS_FUZZ_COMPONENTS)
  target_compile_options(${component} PRIVATE -fsanitize=fuzzer-no-link ${TWINMCS_FUZZ_SANITIZERS})
endforeach()

# twinmcs_add_fuzzer(NAME SOURCE LIBS lib...): a libFuzzer executable of SOURCE and the shared harness.
function(twinmcs_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source} FuzzHarness.cpp)
  target_compile_options(${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer ${TWINMCS_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${TWINMCS_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
endfunction()

twinmcs_add_fuzzer(fuzz_scenario_loader fuzz_scenario_loader.cpp LIBS twinmcs_io twinmcs_validity)
twinmcs_add_fuzzer(fuzz_plan_reader fuzz_plan_reader.cpp LIBS twinmcs_io twinmcs_validity)
