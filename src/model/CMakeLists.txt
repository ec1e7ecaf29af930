# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(model
  SOURCES ModelError.cpp WorldBounds.cpp RobotSpec.cpp StickSpec.cpp ObstacleMotion.cpp Obstacle.cpp
          PairSpec.cpp Scenario.cpp PairTrajectory.cpp Plan.cpp
  PUBLIC_DEPS ompl::ompl Eigen3::Eigen)
