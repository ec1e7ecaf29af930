# SPDX-License-Identifier: BSD-3-Clause
# The Python package twinmcs: the pybind11 extension twinmcs._twinmcs over the shared library, and __init__.py.
# In the build tree it is build/python/twinmcs (PYTHONPATH=build/python); `cmake --install` puts it into the
# prefix's Python site directory, TWINMCS_PYTHON_INSTALL_DIR (relative to the prefix).

set(TWINMCS_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the Python package twinmcs, relative to the prefix")
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/twinmcs)

# NO_EXTRAS: no link-time optimisation and no stripping; the module is glue, the planning happens in the library.
pybind11_add_module(twinmcs_python MODULE NO_EXTRAS src/Module.cpp src/ScenarioBindings.cpp src/PlanningBindings.cpp
  src/CheckingBindings.cpp src/SetupBindings.cpp)
target_compile_options(twinmcs_python PRIVATE -Wall -Wextra)
target_link_libraries(twinmcs_python PRIVATE twinmcs)
file(RELATIVE_PATH module_to_lib "${CMAKE_INSTALL_PREFIX}/${TWINMCS_PYTHON_INSTALL_DIR}/twinmcs"
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(twinmcs_python PROPERTIES OUTPUT_NAME _twinmcs LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${module_to_lib}")
configure_file(twinmcs/__init__.py ${package_dir}/__init__.py COPYONLY)

install(TARGETS twinmcs_python LIBRARY DESTINATION ${TWINMCS_PYTHON_INSTALL_DIR}/twinmcs)
install(FILES twinmcs/__init__.py DESTINATION ${TWINMCS_PYTHON_INSTALL_DIR}/twinmcs)
