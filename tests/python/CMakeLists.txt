# SPDX-License-Identifier: BSD-3-Clause
# The Python package, tested with pytest from the build tree (PYTHONPATH=build/python), beside the built CLI.
add_test(NAME test_python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_python PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TWINMCS_CLI=$<TARGET_FILE:twinmcs-cli>")
