// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>

#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * Reads runs.csv (RunTable) back into run records: what `--resume` and `twinmcs bench-merge` read from a
     * bench folder's journal.csv and what a bench wrote. Columns are found by name. Each row must be a run of
     * the matrix given: its spec (parameters and iteration budget included) is the matrix's, and its
     * scenario_file, obstacles, dynamic and time_limit cells must agree with it. Numbers read back exactly as
     * RunTable wrote them, so a table read and written again is the same text.
     */
    class RunTableReader
    {
    public:
        /** A reader of runs of `matrix`. */
        explicit RunTableReader(std::vector<RunSpec> matrix);

        /**
         * The records of `text`, in its row order.
         * @param text the CSV text.
         * @param source its file name, for messages.
         * @param allowCutLastRow if true, a last row without its line end (a writer killed mid-row) is left out;
         *        otherwise it is read.
         * @throws InputError naming the source, the row ("row 3", 1-based after the header) or run, and the
         *         column, for a missing column, a malformed cell, a run not in the matrix, a cell that
         *         disagrees with the matrix, or a run given twice.
         */
        std::vector<RunRecord> read(const std::string &text, const std::string &source, bool allowCutLastRow) const;

    private:
        std::vector<RunSpec> matrix_;
    };
}  // namespace twinmcs
