# SPDX-License-Identifier: BSD-3-Clause
# Finds every dependency of twinmcs, all from Debian 12 packages.
include(GNUInstallDirs)
find_package(ompl REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options unit_test_framework filesystem)
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)
include(TwinmcsOmplTarget)
if(TWINMCS_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    # Debian's interpreter, the one python3-numpy, python3-pytest and pybind11-dev are for (not one that comes
    # earlier in PATH, such as a pyenv shim).
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()
