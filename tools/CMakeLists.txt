# SPDX-License-Identifier: BSD-3-Clause
# Writes and checks the shipped worlds (docs/scenarios.md, "Generated worlds"):
# `build/tools/twinmcs_make_worlds OUT_DIR`. The worlds themselves are the worlds component (src/worlds).
add_executable(twinmcs_make_worlds make_worlds.cpp)
target_compile_options(twinmcs_make_worlds PRIVATE -Wall -Wextra)
target_link_libraries(twinmcs_make_worlds PRIVATE twinmcs_worlds twinmcs_planners twinmcs_io)
