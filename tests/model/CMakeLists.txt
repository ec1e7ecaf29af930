# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_model SOURCES test_model.cpp LIBS twinmcs_model)
