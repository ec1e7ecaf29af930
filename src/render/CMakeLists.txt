# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(render
  SOURCES Renderer.cpp Picture.cpp Canvas.cpp SceneDrawing.cpp Legend.cpp RenderSupport.cpp AnimatedSvg.cpp BarChart.cpp
    HtmlViewer.cpp
  PUBLIC_DEPS twinmcs_files twinmcs_model
  PRIVATE_DEPS PkgConfig::Cairo)
