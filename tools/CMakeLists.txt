# SPDX-License-Identifier: BSD-3-Clause
# The world generator (docs/scenarios.md, "Generated worlds"): `build/tools/twinmcs_make_worlds OUT_DIR`.
# The worlds themselves are a small library, so that tests/tools/ can compare them with scenarios/worlds/.
add_library(twinmcs_worlds STATIC Worlds.cpp)
# No fused multiply-adds (clang contracts by default, GCC in GNU mode): the random worlds' numbers must come
# out the same on every machine.
target_compile_options(twinmcs_worlds PRIVATE -Wall -Wextra -ffp-contract=off)
target_include_directories(twinmcs_worlds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(twinmcs_worlds PUBLIC twinmcs_io)
add_executable(twinmcs_make_worlds make_worlds.cpp)
target_compile_options(twinmcs_make_worlds PRIVATE -Wall -Wextra)
target_link_libraries(twinmcs_make_worlds PRIVATE twinmcs_worlds twinmcs_planners twinmcs_io)
