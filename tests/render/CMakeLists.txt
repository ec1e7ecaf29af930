# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_render_renderer SOURCES test_renderer.cpp LIBS twinmcs_render PkgConfig::Cairo)
twinmcs_add_test(test_render_animated_svg SOURCES test_animated_svg.cpp LIBS twinmcs_render)
twinmcs_add_test(test_render_bar_chart SOURCES test_bar_chart.cpp LIBS twinmcs_render PkgConfig::Cairo)
