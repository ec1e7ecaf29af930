# SPDX-License-Identifier: BSD-3-Clause
# tools/: the committed worlds in scenarios/worlds/ are what the generator makes; the program itself is run
# with --no-check ($TWINMCS_MAKE_WORLDS).
twinmcs_add_test(test_make_worlds SOURCES test_make_worlds.cpp LIBS twinmcs_worlds twinmcs_io)
add_dependencies(test_make_worlds twinmcs_make_worlds)
set_tests_properties(test_make_worlds PROPERTIES
  ENVIRONMENT "TWINMCS_MAKE_WORLDS=$<TARGET_FILE:twinmcs_make_worlds>;TWINMCS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}")
