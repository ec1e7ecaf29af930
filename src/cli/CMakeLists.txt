# SPDX-License-Identifier: BSD-3-Clause
add_executable(twinmcs-cli main.cpp CommandLine.cpp CommandIo.cpp PlanCommand.cpp ValidateCommand.cpp PlannersCommand.cpp RenderCommand.cpp BenchCommand.cpp
  BenchMergeCommand.cpp ImportMapCommand.cpp GenerateCommand.cpp EndpointCheck.cpp)
set_target_properties(twinmcs-cli PROPERTIES OUTPUT_NAME twinmcs)
target_compile_options(twinmcs-cli PRIVATE -Wall -Wextra)
target_link_libraries(twinmcs-cli PRIVATE twinmcs Boost::program_options)
