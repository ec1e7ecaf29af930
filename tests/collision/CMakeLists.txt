# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_collision_planar_geometry SOURCES test_planar_geometry.cpp LIBS twinmcs_collision)
twinmcs_add_test(test_collision_convex_decomposition SOURCES test_convex_decomposition.cpp LIBS twinmcs_collision)
twinmcs_add_test(test_collision_world SOURCES test_collision_world.cpp LIBS twinmcs_collision)
# The world test also checks the private broadphase (src/collision/StaticBroadphase.h) directly.
target_include_directories(test_collision_world PRIVATE ${PROJECT_SOURCE_DIR}/src)
