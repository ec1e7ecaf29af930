# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(io
  SOURCES ScenarioError.cpp ScenarioLoader.cpp YamlDocument.cpp PolygonCheck.cpp PlanJson.cpp
  PUBLIC_DEPS twinmcs_model
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json Boost::headers)
