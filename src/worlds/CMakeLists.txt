# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(worlds
  SOURCES WorldGenerator.cpp CircleField.cpp MazeWorld.cpp FixedWorlds.cpp PaperWorld.cpp ScaleWorld.cpp
    MapImport.cpp
  PUBLIC_DEPS twinmcs_io twinmcs_model)
# No fused multiply-adds (clang contracts by default, GCC in GNU mode): the random worlds' numbers must come
# out the same on every machine.
target_compile_options(twinmcs_worlds_objects PRIVATE -ffp-contract=off)
