# SPDX-License-Identifier: BSD-3-Clause
configure_file(Version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp @ONLY)
twinmcs_add_component(model
  SOURCES ModelError.cpp NumberText.cpp WorldBounds.cpp RobotSpec.cpp StickSpec.cpp ObstacleMotion.cpp Obstacle.cpp
          PairSpec.cpp Scenario.cpp PairTrajectory.cpp Plan.cpp OccupancyMap.cpp ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp
  PUBLIC_DEPS Eigen3::Eigen)
