# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_worlds_map_import SOURCES test_map_import.cpp LIBS twinmcs_worlds)
twinmcs_add_test(test_worlds_world_generator SOURCES test_world_generator.cpp LIBS twinmcs_worlds)
