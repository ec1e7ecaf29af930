# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the command-line tool: they run the built twinmcs executable ($TWINMCS_CLI).
twinmcs_add_test(test_cli_plan_command SOURCES test_plan_command.cpp LIBS twinmcs Boost::filesystem)
# One executable, two CTest tests (static; dynamic and the shared opening), so that they run side by side.
twinmcs_add_test(test_cli_planners_on_paper_scenarios SOURCES test_planners_on_paper_scenarios.cpp
  LIBS twinmcs Boost::filesystem ARGS --run_test=every_planner_every_static_paper_scenario_validates)
twinmcs_add_test_run(test_cli_planners_on_dynamic_scenarios test_cli_planners_on_paper_scenarios
  ARGS --run_test=every_dynamic_planner_every_dynamic_scenario_validates --run_test=two_pairs_through_one_opening)
# The longest tests start first (COST), so that the rest fill the other core around them.
# Labelled long: left out of the sanitizer suite, where their fixed iteration budgets (the plans do not depend on
# the clock) take too long on a 2-core machine; the normal suite runs them.
set_tests_properties(test_cli_planners_on_paper_scenarios test_cli_planners_on_dynamic_scenarios
  PROPERTIES TIMEOUT 900 COST 100 LABELS long)
twinmcs_add_test(test_cli_validate_and_render_commands SOURCES test_validate_and_render_commands.cpp
  LIBS twinmcs Boost::filesystem)
twinmcs_add_test(test_cli_bench_command SOURCES test_bench_command.cpp LIBS twinmcs Boost::filesystem)
twinmcs_add_test(test_cli_atomic_outputs SOURCES test_atomic_outputs.cpp LIBS Boost::filesystem)
twinmcs_add_test(test_cli_paper_reading_reproduces SOURCES test_paper_reading_reproduces.cpp
  LIBS Boost::filesystem)
# Labelled golden: its figures are the release build's; the sanitizer suite leaves it out (the same code runs
# there in test_planners_static_plans_unchanged).
set_tests_properties(test_cli_paper_reading_reproduces PROPERTIES TIMEOUT 900 COST 50 LABELS golden)
twinmcs_add_test(test_cli_conventions SOURCES test_cli_conventions.cpp LIBS twinmcs Boost::filesystem)
twinmcs_add_test(test_cli_import_and_generate SOURCES test_import_and_generate.cpp LIBS twinmcs Boost::filesystem)
twinmcs_add_test(test_cli_viewer SOURCES test_viewer.cpp LIBS twinmcs Boost::filesystem nlohmann_json::nlohmann_json)
# Sharded, resumed and merged benches (docs/cluster.md).
twinmcs_add_test(test_cli_bench_sweeps SOURCES test_bench_sweeps.cpp LIBS twinmcs Boost::filesystem)
