# SPDX-License-Identifier: BSD-3-Clause
# The JSON Schemas in schemas/ against every shipped scenario, the bad fixtures, the golden plans and plans that
# the built twinmcs writes (test_schemas.py says which). Needs python3 with jsonschema, yaml and pytest: Debian's
# python3-jsonschema, python3-yaml and python3-pytest (scripts/install-deps.sh), for the interpreter that
# cmake/TwinmcsDependencies.cmake finds. A missing module fails the test.
# --basetemp: the plans the tool writes go to a directory here that pytest empties at each run.
add_test(NAME test_schemas
  COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q -rfE
          --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-tmp ${CMAKE_CURRENT_SOURCE_DIR}/test_schemas.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_schemas PROPERTIES TIMEOUT 600
  ENVIRONMENT "TWINMCS_CLI=$<TARGET_FILE:twinmcs-cli>;PYTHONDONTWRITEBYTECODE=1")
