# SPDX-License-Identifier: BSD-3-Clause
# Installs twinmcs into a scratch prefix, then configures, builds and runs a tiny downstream project that
# does find_package(twinmcs) and links twinmcs::twinmcs; and, when built, imports the installed Python package.
add_test(NAME test_install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/install-test
          $<$<BOOL:${TWINMCS_BUILD_PYTHON}>:${TWINMCS_PYTHON_INSTALL_DIR}> ${Python3_EXECUTABLE})
set_tests_properties(test_install_consumer PROPERTIES TIMEOUT 600)
