# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_files_atomic_file SOURCES test_atomic_file.cpp LIBS twinmcs_files)
