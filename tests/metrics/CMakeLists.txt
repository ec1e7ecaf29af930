# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_metrics_path_metrics SOURCES test_path_metrics.cpp LIBS twinmcs_metrics)
