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
# Python: the interpreter for the Python tests (tests/python, tests/schemas), and with TWINMCS_BUILD_PYTHON the
# headers and pybind11 for the package (python/). Debian's interpreter first: python3-numpy, python3-pytest,
# python3-jsonschema and pybind11-dev are for it, and a python3 earlier on PATH (a pyenv shim, a virtualenv) may
# lack them; -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(TWINMCS_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()
