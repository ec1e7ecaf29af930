# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(io
  SOURCES InputError.cpp ScenarioLoader.cpp YamlDocument.cpp PolygonCheck.cpp PlanJson.cpp
  MessageText.cpp ScenarioWriter.cpp InputText.cpp OccupancyMapLoader.cpp MapImage.cpp
  PUBLIC_DEPS twinmcs_model twinmcs_files ompl::ompl
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json Boost::headers PkgConfig::Cairo)
# Boost 1.74's own Boost.Math headers include a deprecated Boost header; that is not ours to fix.
# Boost.Geometry 1.74's rescaling to 64-bit integers overflows (undefined behaviour, found by fuzzing) on outlines
# whose coordinates span many orders of magnitude; its authors turn it off by default in later versions.
set_source_files_properties(PolygonCheck.cpp PROPERTIES
  COMPILE_DEFINITIONS "BOOST_ALLOW_DEPRECATED_HEADERS;BOOST_GEOMETRY_NO_ROBUSTNESS")
