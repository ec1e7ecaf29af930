# SPDX-License-Identifier: BSD-3-Clause
# OMPL 1.5.2 exports only variables (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES); wrap them in the imported
# target ompl::ompl that OMPL >= 1.7 provides, so every consumer links one target.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
