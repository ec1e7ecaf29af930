// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * The output folder of a bench (`twinmcs bench --out DIR`) and what in it the bench owns: what it writes and
     * nothing else.
     *
     * - In DIR: benchmark.log, runs.csv, report.md and the figures `figNN-METRIC-static.png` or `-dynamic.png`
     *   (BenchFigures::fileNames()), bench.json and journal.csv (BenchSession);
     * - in DIR/experiments: `SCENARIO.log` (a scenario name, [A-Za-z0-9_.-]+);
     * - in DIR/logs: `RUN.log`, and in DIR/plans: `RUN.json`, RUN a run id (RunRecord::id(),
     *   "SCENARIO__PLANNER__seedN");
     * - beside each of these, the temporary files of its atomic write, ".NAME.tmp.PID.N"
     *   (writeFileAtomically), which an interrupted writer leaves.
     *
     * Anything else, in DIR or in those subfolders (files of other names, other folders), is not the bench's.
     */
    class BenchOutputFolder
    {
    public:
        /** The folder at `path` (which need not exist). */
        explicit BenchOutputFolder(std::string path);

        /** The folder's path, as given. */
        const std::string &path() const { return path_; }

        /**
         * True if the folder does not exist or has no entry at all.
         * @throws ompl::Exception if `path` exists and is not a folder, or cannot be read.
         */
        bool empty() const;

        /**
         * The files of the folder that the bench owns (regular files or links of the names above), as paths
         * relative to it ("runs.csv", "logs/open__rrt__seed1.log"), sorted; the subfolders are not listed.
         * @throws ompl::Exception if a folder cannot be read.
         */
        std::vector<std::string> ownedEntries() const;

        /**
         * The entries of the folder that the bench does not own, relative to it and sorted: those directly in it
         * and those directly in experiments/, logs/ and plans/ (a foreign folder is one entry, its content not
         * listed).
         * @throws ompl::Exception if a folder cannot be read.
         */
        std::vector<std::string> foreignEntries() const;

        /**
         * Removes ownedEntries(), then each of experiments/, logs/ and plans/ that is left empty. Nothing else is
         * touched.
         * @return the number of files removed.
         * @throws ompl::Exception, before removing anything, if an entry has a name the bench writes but the
         *         wrong kind (e.g. a folder named runs.csv, or a file or link named logs), as the bench could not
         *         write there; or if an entry cannot be removed.
         */
        std::size_t removeOwned() const;

        /** The names of the files the bench writes directly in the folder. */
        static std::vector<std::string> ownedFiles();

        /** The names of the subfolders the bench writes: experiments, logs, plans. */
        static std::vector<std::string> ownedFolders();

    private:
        std::string path_;
    };
}  // namespace twinmcs
