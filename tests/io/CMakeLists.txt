# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_io_scenario_loader SOURCES test_scenario_loader.cpp LIBS twinmcs_io)
twinmcs_add_test(test_io_plan_json SOURCES test_plan_json.cpp LIBS twinmcs_io)
# Replays tests/data/fuzz-regressions/ and the seed corpora through the fuzz targets' harness (fuzz/).
twinmcs_add_test(test_io_fuzz_regressions SOURCES test_fuzz_regressions.cpp ${PROJECT_SOURCE_DIR}/fuzz/FuzzHarness.cpp
  LIBS twinmcs_io twinmcs_validity)
target_include_directories(test_io_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
twinmcs_add_test(test_io_scenario_writer SOURCES test_scenario_writer.cpp LIBS twinmcs_io)
twinmcs_add_test(test_io_atomic_file SOURCES test_atomic_file.cpp LIBS twinmcs_io)
