// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/BenchManifest.h>
#include <twinmcs/bench/BenchMatrix.h>
#include <twinmcs/bench/RunRecord.h>

#include <optional>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * The shards of one bench joined into the whole bench (`twinmcs bench-merge DIR... --out DIR`). Each shard
     * folder's bench.json and journal.csv are read; the shards must be of one binary and one run matrix, with
     * the same shard count, every run of the matrix in exactly one of them. The merged records are in matrix
     * order; written with BenchSession they give the files an unsharded bench of the matrix writes, apart
     * from what depends on timing (planning and wall times, memory, the benchmark logs' time totals and start
     * time) and on where the folders are.
     */
    class BenchMerge
    {
    public:
        /**
         * Reads and checks the shards.
         * @param shards the shard folders (at least one).
         * @throws ompl::Exception naming the folder and, where one is at fault, the run, if a folder has no
         *         bench.json, two shards differ in binary, matrix or shard count, a run is in two shards (saying
         *         whether their results differ), a run of the matrix is in none, or a scenario file changed since
         *         (its fingerprint); InputError if a bench.json, journal.csv or scenario is malformed.
         */
        explicit BenchMerge(std::vector<std::string> shards);

        /** The run matrix, rebuilt from the scenario files and settings of the shards. */
        const BenchMatrix &matrix() const { return *matrix_; }
        /** The merged records, in matrix order; each log path still the shard's. */
        const std::vector<RunRecord> &records() const { return records_; }
        /** The first shard's manifest. */
        const BenchManifest &first() const { return manifests_.front(); }
        /** The shard folder of each record. */
        const std::vector<std::string> &folderOfRecords() const { return folderOf_; }

        /**
         * The command of the unsharded bench: `twinmcs bench` and the first shard's arguments without --shard,
         * --resume and --force, its --out replaced by `out`.
         */
        std::string command(const std::string &out) const;

        /**
         * Writes the whole bench into `out`: copies each run's log and plan file from its shard into
         * out/logs and out/plans, then writes bench.json (shard 1/1, merged_from the shards), journal.csv
         * and the bench's files (BenchSession::write) with the records' logs in `out`, the first shard's host
         * and CPU, the earliest start time, and the first shard's jobs.
         * @throws std::exception if a file cannot be copied or written.
         */
        void write(const std::string &out) const;

    private:
        std::vector<std::string> shards_;
        std::vector<BenchManifest> manifests_;
        std::optional<BenchMatrix> matrix_;
        std::vector<RunRecord> records_;
        std::vector<std::string> folderOf_;
    };
}  // namespace twinmcs
