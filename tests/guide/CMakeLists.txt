# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_guide_pair_guide SOURCES test_pair_guide.cpp LIBS twinmcs_guide)
