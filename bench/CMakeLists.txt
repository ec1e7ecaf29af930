# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark micro-benchmarks: `build/bench/bench_validity`.
find_package(benchmark REQUIRED)
add_executable(bench_validity bench_validity.cpp)
target_compile_options(bench_validity PRIVATE -Wall -Wextra)
target_link_libraries(bench_validity PRIVATE twinmcs_planners twinmcs_io benchmark::benchmark)
add_executable(discrete_vs_certified discrete_vs_certified.cpp)
target_compile_options(discrete_vs_certified PRIVATE -Wall -Wextra)
target_link_libraries(discrete_vs_certified PRIVATE twinmcs_planners twinmcs_io)
