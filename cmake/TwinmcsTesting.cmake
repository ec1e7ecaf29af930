# SPDX-License-Identifier: BSD-3-Clause
# twinmcs_add_test(NAME SOURCES file... LIBS lib... [ARGS ...])
# One Boost.Test executable per test file, registered with CTest and run from the source tree's root
# so that tests can read scenarios/ and tests/data/.
function(twinmcs_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra -O1)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  if(ARG_LIBS MATCHES "twinmcs_")
    twinmcs_use_pch(${name} twinmcs_test_pch)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Boost::unit_test_framework)
  twinmcs_add_test_run(${name} ${name} ARGS ${ARG_ARGS})
endfunction()

# twinmcs_add_test_run(NAME EXECUTABLE [ARGS ...])
# A further CTest test that runs the test executable EXECUTABLE (made by twinmcs_add_test) with ARGS, e.g.
# some of its test cases (--run_test=...), in the same environment.
function(twinmcs_add_test_run name executable)
  cmake_parse_arguments(ARG "" "" "ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${executable} ${ARG_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "TWINMCS_CLI=$<TARGET_FILE:twinmcs-cli>")
endfunction()
