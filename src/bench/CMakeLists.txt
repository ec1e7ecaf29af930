# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(bench
  SOURCES RunRecord.cpp PlannerConfig.cpp BenchStatistics.cpp TextFormat.cpp BenchmarkLogWriter.cpp RunTable.cpp
    BenchReport.cpp BenchFigures.cpp BenchProgress.cpp ChildProcess.cpp SignalInterruption.cpp
    RunClassifier.cpp BenchRunner.cpp BenchOutputFolder.cpp BenchMatrix.cpp BenchSession.cpp
    BenchShard.cpp BenchManifest.cpp RunTableReader.cpp BenchMerge.cpp
  PUBLIC_DEPS twinmcs_planners twinmcs_render twinmcs_validity twinmcs_metrics twinmcs_io twinmcs_model ompl::ompl
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
