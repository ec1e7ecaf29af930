# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_io_scenario_loader SOURCES test_scenario_loader.cpp LIBS twinmcs_io)
twinmcs_add_test(test_io_plan_json SOURCES test_plan_json.cpp LIBS twinmcs_io)
