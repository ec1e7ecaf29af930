# SPDX-License-Identifier: BSD-3-Clause
# The `docs` target: the API reference of the public headers with Doxygen (Doxyfile.in), into
# ${CMAKE_CURRENT_BINARY_DIR}/html (build/docs/html). Not part of `all`. Any Doxygen warning fails it. Without
# Doxygen (scripts/install-deps.sh installs it) the target is still there and fails, saying so.
find_package(Doxygen)
if(DOXYGEN_FOUND)
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "API reference: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "docs: Doxygen not found (scripts/install-deps.sh installs it)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
