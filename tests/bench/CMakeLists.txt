# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_test(test_bench_run_table SOURCES test_run_table.cpp LIBS twinmcs_bench twinmcs_io)
twinmcs_add_test(test_bench_report SOURCES test_bench_report.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_benchmark_log_writer SOURCES test_benchmark_log_writer.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_figures SOURCES test_bench_figures.cpp LIBS twinmcs_bench)
# Runs child processes: fake planners (shell scripts) and the real tool ($TWINMCS_CLI).
twinmcs_add_test(test_bench_runner SOURCES test_bench_runner.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_output_folder SOURCES test_bench_output_folder.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_signal_interruption SOURCES test_signal_interruption.cpp LIBS twinmcs_bench)
# Signals a real bench ($TWINMCS_CLI) while its runs are going.
twinmcs_add_test(test_bench_interruption SOURCES test_bench_interruption.cpp LIBS twinmcs_bench)
# The run outcome rules, without child processes.
twinmcs_add_test(test_bench_run_classifier SOURCES test_run_classifier.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_shard SOURCES test_bench_shard.cpp LIBS twinmcs_bench)
twinmcs_add_test(test_bench_run_table_reader SOURCES test_run_table_reader.cpp LIBS twinmcs_bench)
