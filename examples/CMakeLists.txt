# SPDX-License-Identifier: BSD-3-Clause
# Examples use only the installed API (twinmcs::twinmcs) and Boost.Program_options for their command line. Each
# is also a CTest smoke test, run from the repository root with the given arguments, and its command line is
# tested: --help, and bad arguments refused with one message and exit status 2 (check_command_line.sh).
function(twinmcs_add_example name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PRIVATE twinmcs::twinmcs Boost::program_options)
  if(TWINMCS_BUILD_TESTS)
    add_test(NAME ${name} COMMAND ${name} ${ARGN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 60)
    add_test(NAME ${name}_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_command_line.sh
             $<TARGET_FILE:${name}> help)
  endif()
endfunction()

# twinmcs_example_refuses(NAME CASE TEXT ARG...): example NAME given ARG... exits 2 with one message holding TEXT.
function(twinmcs_example_refuses name case text)
  if(TWINMCS_BUILD_TESTS)
    add_test(NAME ${name}_refuses_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_command_line.sh
             $<TARGET_FILE:${name}> refuses ${text} ${ARGN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endfunction()

twinmcs_add_example(example_paper_scenario paper_scenario.cpp scenarios/paper-static-10.yaml 5)
twinmcs_example_refuses(example_paper_scenario extra_operand "too many positional options"
  scenarios/paper-static-10.yaml 5 6)
twinmcs_example_refuses(example_paper_scenario zero_time_limit "--time-limit must be positive, got 0"
  --time-limit 0)
twinmcs_add_example(example_se2_twinmcs_vs_rrtconnect se2_twinmcs_vs_rrtconnect.cpp 5)
twinmcs_example_refuses(example_se2_twinmcs_vs_rrtconnect not_a_number "the argument ('abc') for option '--time-limit' is invalid"
  abc)
twinmcs_example_refuses(example_se2_twinmcs_vs_rrtconnect negative_time_limit "--time-limit must be positive, got -1"
  --time-limit -1)
twinmcs_add_example(example_paper_scenario_twinmcs paper_scenario_twinmcs.cpp scenarios/paper-static-10.yaml 10)
twinmcs_example_refuses(example_paper_scenario_twinmcs negative_seed "--seed must be 1 to 4294967295, got -1"
  --seed -1)
twinmcs_example_refuses(example_paper_scenario_twinmcs unknown_option "unrecognised option '--bogus'" --bogus)
twinmcs_add_example(example_compare_planners compare_planners.cpp scenarios/paper-static-8.yaml 2 2
  ${PROJECT_BINARY_DIR}/compare_planners.log)
twinmcs_example_refuses(example_compare_planners zero_runs "--runs must be 1 to 100000, got 0" --runs 0)
twinmcs_example_refuses(example_compare_planners runs_not_a_number "the argument ('x') for option '--runs' is invalid"
  scenarios/paper-static-8.yaml x)

# The Python example, run against the package in the build tree.
if(TWINMCS_BUILD_PYTHON AND TWINMCS_BUILD_TESTS)
  add_test(NAME example_plan_and_plot_py
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan_and_plot.py scenarios/paper-static-10.yaml
            --out ${CMAKE_CURRENT_BINARY_DIR}/plan_and_plot.png
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_plan_and_plot_py PROPERTIES TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/matplotlib")
endif()
