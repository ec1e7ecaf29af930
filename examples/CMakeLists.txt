# SPDX-License-Identifier: BSD-3-Clause
# Examples use only the installed API (twinmcs::twinmcs).
add_executable(example_paper_scenario paper_scenario.cpp)
target_compile_options(example_paper_scenario PRIVATE -Wall -Wextra)
target_link_libraries(example_paper_scenario PRIVATE twinmcs::twinmcs)
if(TWINMCS_BUILD_TESTS)
  add_test(NAME example_paper_scenario COMMAND example_paper_scenario scenarios/paper-static-10.yaml 5
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
