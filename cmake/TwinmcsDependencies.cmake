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
