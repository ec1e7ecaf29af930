# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(planners
  SOURCES PlannerRegistry.cpp PlannerParameters.cpp PlanSeeding.cpp RejectionPathLengthObjective.cpp ScenarioSetup.cpp ScenarioPlanner.cpp
    StepFitness.cpp StepRecovery.cpp StepYield.cpp PathImprover.cpp StepwiseAnytime.cpp StepwisePlanner.cpp StepwiseParameters.cpp StepwiseStep.cpp
    StepwiseGuidance.cpp PairEncoding.cpp PairEncodingGuides.cpp RealVectorEncoding.cpp TwinMCS.cpp CuckooSearchPlanner.cpp
    ImperialistFireflyPlanner.cpp ArtificialBeeColonyPlanner.cpp
    RectangleDetour.cpp ShortestDistancePlanner.cpp PrioritizedPlanner.cpp STRRTstar.cpp
  PUBLIC_DEPS twinmcs_guide twinmcs_optimizers twinmcs_validity twinmcs_metrics twinmcs_state_spaces twinmcs_collision twinmcs_model ompl::ompl)
