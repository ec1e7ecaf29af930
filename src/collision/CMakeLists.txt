# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(collision
  SOURCES
    PlanarGeometry.cpp
    ConvexDecomposition.cpp
    ConvexPiece.cpp
    PairGeometry.cpp
    StaticBroadphase.cpp
    CollisionWorld.cpp
  PUBLIC_DEPS twinmcs_model fcl)
