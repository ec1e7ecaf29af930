# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(metrics SOURCES PathMetrics.cpp PUBLIC_DEPS twinmcs_model ompl::ompl)
