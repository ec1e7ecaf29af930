# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_validity_certified_motion_validator SOURCES test_certified_motion_validator.cpp LIBS twinmcs_planners)
