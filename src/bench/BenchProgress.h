// SPDX-License-Identifier: BSD-3-Clause
// The bench's progress bar (private to src/bench).
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace twinmcs
{
    /**
     * The progress bar of BenchRunner: runs done of total, failures and the expected time left. On a terminal
     * it is redrawn in place with '\r'; otherwise one line is written every 5 % of the runs (and at the end).
     */
    class BenchProgress
    {
    public:
        /** A bar for `total` runs on `out` (null: nowhere), drawn at once on a terminal. */
        BenchProgress(std::ostream *out, bool terminal, std::size_t total);

        /** One more run is done; `success`: it succeeded (RunRecord::succeeded()). */
        void finished(bool success);

        /** A stop was requested: says, on a line of its own, how many runs are stopped and how many never start. */
        void stopping(std::size_t running, std::size_t notStarted);

        /** On a terminal, redraws about once a second, so that the clock moves during long runs. */
        void tick();

    private:
        using Clock = std::chrono::steady_clock;

        void draw();

        std::ostream *out_;
        bool terminal_;
        std::size_t total_;
        std::size_t done_{0};
        std::size_t failed_{0};
        int lastBucket_{-1};
        std::size_t previousWidth_{0};
        Clock::time_point started_;
        Clock::time_point drawn_;
    };
}  // namespace twinmcs
