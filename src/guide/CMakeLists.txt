# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(guide
  SOURCES PairGuide.cpp PairGuideSearch.cpp GuideCache.cpp
  PUBLIC_DEPS twinmcs_collision twinmcs_model)
