# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(optimizers
  SOURCES LevyFlight.cpp CuckooSearch.cpp ModifiedCuckooSearch.cpp ImperialistFireflySearch.cpp
    Empires.cpp FireflyMove.cpp
    ArtificialBeeColony.cpp OptimizerSupport.cpp
  PUBLIC_DEPS twinmcs_model ompl::ompl)
