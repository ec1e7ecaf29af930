// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/BenchMatrix.h>
#include <twinmcs/bench/BenchShard.h>

#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * bench.json (FORMATS.md section 6, schemas/bench.schema.json): what a bench folder holds runs of. Written
     * by `twinmcs bench` before its first run and by `twinmcs bench-merge`; read by `--resume` and by the merge.
     * It names the binary (version and a fingerprint of the executable), the run matrix (scenario files with a
     * fingerprint of their bytes, planners, parameters, seeds and limits), the shard and its run ids, and the
     * command, jobs, host, CPU and start time of the bench.
     */
    struct BenchManifest
    {
        /** twinmcs::version(). */
        std::string twinmcsVersion;
        /** OMPL's version, e.g. "1.5.2". */
        std::string omplVersion;
        /** fingerprint() of the twinmcs executable that ran the bench. */
        std::string executable;
        /** The machine's host name. */
        std::string host;
        /** The CPU description (lscpu's output); may be empty. */
        std::string cpuInfo;
        /** When the bench started, local time "YYYY-MM-DD HH:MM:SS". */
        std::string startTime;
        /** The bench's arguments after `twinmcs bench`, as given. */
        std::vector<std::string> args;
        /** Parallel runs (--jobs). */
        unsigned jobs{1};
        /** The scenario files, as given. */
        std::vector<std::string> scenarioFiles;
        /** The scenarios' names, one per file. */
        std::vector<std::string> scenarioNames;
        /** fingerprint() of each scenario file. */
        std::vector<std::string> scenarioFingerprints;
        /** The planners, seeds and limits. */
        BenchMatrixSettings settings;
        /** The part of the matrix the folder holds. */
        BenchShard shard;
        /** The run ids of that part, in matrix order. */
        std::vector<std::string> runs;
        /** For a merged folder: the shard folders it was merged from, in order; empty otherwise. */
        std::vector<std::string> mergedFrom;

        /**
         * The manifest of `shard` of `matrix`, for this binary and machine, now.
         * @throws ompl::Exception if a scenario file or the executable cannot be read.
         */
        static BenchManifest describe(const BenchMatrix &matrix, const BenchShard &shard);

        /** The JSON text (one object, two-space indented, ending with a newline). */
        std::string json() const;

        /**
         * Reads the bench.json at `path`.
         * @throws InputError naming the file, the key and the reason if it cannot be read, is not JSON, is not
         *         format "twinmcs-bench/1", or a key is missing or of the wrong type.
         */
        static BenchManifest read(const std::string &path);

        /**
         * Why `other` is not a bench of the same matrix as this one: the first of the scenario files, their
         * names or fingerprints, planners, parameters, seeds, seed offset, time limit, iteration budget, memory
         * limit or kill deadline that differs, "KEY is A THIS and B OTHER" (bench.json's key and values); empty if
         * none does.
         */
        std::string matrixDifference(const BenchManifest &other, const std::string &thisName = "here",
                                     const std::string &otherName = "there") const;

        /**
         * Why `other` is not from the same binary: its twinmcs version, OMPL version or executable differs;
         * empty if they agree.
         */
        std::string binaryDifference(const BenchManifest &other) const;

        /**
         * "twinmcs bench" and `args`, each quoted for a POSIX shell where it needs to be: the command line that
         * report.md and the benchmark logs show.
         */
        static std::string commandOf(const std::vector<std::string> &args);

        /**
         * "fnv1a64:" and the 16 hex digits of the FNV-1a hash of the file's bytes, and ":" its size.
         * @throws ompl::Exception naming the file if it cannot be read.
         */
        static std::string fingerprint(const std::string &path);
    };
}  // namespace twinmcs
