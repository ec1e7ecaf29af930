# SPDX-License-Identifier: BSD-3-Clause
# Examples use only the installed API (twinmcs::twinmcs).
add_executable(example_paper_scenario paper_scenario.cpp)
target_compile_options(example_paper_scenario PRIVATE -Wall -Wextra)
target_link_libraries(example_paper_scenario PRIVATE twinmcs::twinmcs)
if(TWINMCS_BUILD_TESTS)
  add_test(NAME example_paper_scenario COMMAND example_paper_scenario scenarios/paper-static-10.yaml 5
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

add_executable(example_se2_twinmcs_vs_rrtconnect se2_twinmcs_vs_rrtconnect.cpp)
target_compile_options(example_se2_twinmcs_vs_rrtconnect PRIVATE -Wall -Wextra)
target_link_libraries(example_se2_twinmcs_vs_rrtconnect PRIVATE twinmcs::twinmcs)
if(TWINMCS_BUILD_TESTS)
  add_test(NAME example_se2_twinmcs_vs_rrtconnect COMMAND example_se2_twinmcs_vs_rrtconnect 5
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_se2_twinmcs_vs_rrtconnect PROPERTIES TIMEOUT 60)
endif()

add_executable(example_paper_scenario_twinmcs paper_scenario_twinmcs.cpp)
target_compile_options(example_paper_scenario_twinmcs PRIVATE -Wall -Wextra)
target_link_libraries(example_paper_scenario_twinmcs PRIVATE twinmcs::twinmcs)
if(TWINMCS_BUILD_TESTS)
  add_test(NAME example_paper_scenario_twinmcs COMMAND example_paper_scenario_twinmcs scenarios/paper-static-10.yaml 10
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_paper_scenario_twinmcs PROPERTIES TIMEOUT 60)
endif()
