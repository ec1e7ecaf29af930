# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(validity
  SOURCES PairStateView.cpp PairValidityChecker.cpp CertifiedMotionValidator.cpp
    PlanValidator.cpp PlanFormatCheck.cpp GoalCheck.cpp SpeedCheck.cpp ContactCheck.cpp
    SegmentRates.cpp PairSolid.cpp ObstaclePiece.cpp PlanarFcl.cpp ViolationList.cpp
  PUBLIC_DEPS twinmcs_collision twinmcs_state_spaces ompl::ompl
  PRIVATE_DEPS fcl)
