# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark micro-benchmarks: `build/bench/bench_validity`.
find_package(benchmark REQUIRED)
add_executable(bench_validity bench_validity.cpp)
target_compile_options(bench_validity PRIVATE -Wall -Wextra)
target_link_libraries(bench_validity PRIVATE twinmcs_planners twinmcs_io benchmark::benchmark)
add_executable(discrete_vs_certified discrete_vs_certified.cpp)
target_compile_options(discrete_vs_certified PRIVATE -Wall -Wextra)
target_link_libraries(discrete_vs_certified PRIVATE twinmcs_planners twinmcs_io)
add_executable(bench_scale bench_scale.cpp)
target_compile_options(bench_scale PRIVATE -Wall -Wextra)
target_link_libraries(bench_scale PRIVATE twinmcs_worlds twinmcs_planners twinmcs_io)
if(TWINMCS_BUILD_TESTS)
  # Smoke only (no timing assertions): the smallest worlds, so that the benchmark keeps building and running.
  add_test(NAME bench_scale_smoke
    COMMAND bench_scale --max-obstacles 100 --max-pairs 2 --time-limit 2 --state-checks 2000 --motion-checks 200
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_scale_smoke PROPERTIES TIMEOUT 120)
endif()
