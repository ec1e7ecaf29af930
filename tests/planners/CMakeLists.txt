# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_planners_stepwise_planner SOURCES test_stepwise_planner.cpp LIBS twinmcs_planners twinmcs_io)
twinmcs_add_test(test_planners_twin_mcs SOURCES test_twin_mcs.cpp LIBS twinmcs_planners twinmcs_io Boost::filesystem)
set_tests_properties(test_planners_twin_mcs PROPERTIES TIMEOUT 600)
twinmcs_add_test(test_planners_rectangle_detour SOURCES test_rectangle_detour.cpp LIBS twinmcs_planners)
twinmcs_add_test(test_planners_shortest_distance_planner SOURCES test_shortest_distance_planner.cpp
  LIBS twinmcs_planners twinmcs_io)
twinmcs_add_test(test_planners_competitor_planners SOURCES test_competitor_planners.cpp
  LIBS twinmcs_planners twinmcs_io Boost::filesystem)
set_tests_properties(test_planners_competitor_planners PROPERTIES TIMEOUT 600)
twinmcs_add_test(test_planners_dynamic_planning SOURCES test_dynamic_planning.cpp LIBS twinmcs_planners twinmcs_io)
set_tests_properties(test_planners_dynamic_planning PROPERTIES TIMEOUT 600)
twinmcs_add_test(test_planners_static_plans_unchanged SOURCES test_static_plans_unchanged.cpp
  LIBS twinmcs_planners twinmcs_io)
twinmcs_add_test(test_planners_termination SOURCES test_termination.cpp LIBS twinmcs_planners twinmcs_io)
set_tests_properties(test_planners_termination PROPERTIES TIMEOUT 300)
# One executable, three CTest tests: the sweep over every step-wise planner in two (side by side; "long", left
# out of the sanitizer suite) and Twin-MCS alone on every world ("sanitizer", that suite's share).
twinmcs_add_test(test_planners_guided_worlds SOURCES test_guided_worlds.cpp LIBS twinmcs_planners twinmcs_io
  ARGS --run_test=one_pair_worlds)
twinmcs_add_test_run(test_planners_guided_two_pair_worlds test_planners_guided_worlds
  ARGS --run_test=two_pair_worlds --run_test=sealed_goal_ends_promptly)
twinmcs_add_test_run(test_planners_guided_twin_mcs test_planners_guided_worlds ARGS --run_test=twin_mcs_on_every_world)
set_tests_properties(test_planners_guided_worlds test_planners_guided_two_pair_worlds PROPERTIES TIMEOUT 900 COST 80
  LABELS long)
set_tests_properties(test_planners_guided_twin_mcs PROPERTIES TIMEOUT 900 COST 80 LABELS sanitizer)
twinmcs_add_test(test_planners_step_recovery SOURCES test_step_recovery.cpp LIBS twinmcs_planners twinmcs_io)
set_tests_properties(test_planners_step_recovery PROPERTIES TIMEOUT 600)
twinmcs_add_test(test_planners_path_improver SOURCES test_path_improver.cpp LIBS twinmcs_planners twinmcs_io)
set_tests_properties(test_planners_path_improver PROPERTIES TIMEOUT 600)
