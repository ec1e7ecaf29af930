# SPDX-License-Identifier: BSD-3-Clause
# The JSON Schemas of the scenario and plan files (docs/formats.md), installed for outside tools;
# tests/schemas/ checks them against the shipped files.
install(FILES scenario.schema.json plan.schema.json bench.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/twinmcs/schemas)
