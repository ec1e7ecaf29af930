# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_planners_stepwise_planner SOURCES test_stepwise_planner.cpp LIBS twinmcs_planners twinmcs_io)
twinmcs_add_test(test_planners_twin_mcs SOURCES test_twin_mcs.cpp LIBS twinmcs_planners twinmcs_io Boost::filesystem)
set_tests_properties(test_planners_twin_mcs PROPERTIES TIMEOUT 600)
