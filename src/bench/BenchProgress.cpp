// SPDX-License-Identifier: BSD-3-Clause
#include "BenchProgress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace twinmcs
{
    namespace
    {
        // The bar's width in characters, and the share of runs between two lines off a terminal.
        constexpr int kBarWidth = 24;
        constexpr int kLineBuckets = 20;

        std::string clockText(double seconds)
        {
            const long s = std::lround(seconds);
            char text[32];
            std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
            return text;
        }
    }  // namespace

    BenchProgress::BenchProgress(std::ostream *out, bool terminal, std::size_t total)
      : out_(out), terminal_(terminal), total_(total), started_(Clock::now()), drawn_(Clock::now())
    {
        draw();
    }

    void BenchProgress::finished(bool success)
    {
        ++done_;
        failed_ += success ? 0 : 1;
        draw();
    }

    void BenchProgress::stopping(std::size_t running, std::size_t notStarted)
    {
        if (out_ == nullptr)
            return;
        *out_ << (terminal_ && total_ > 0 ? "\n" : "") << "twinmcs bench: stopping after " << done_ << "/" << total_
              << " runs: " << running << " running run(s) stopped, " << notStarted << " not started\n"
              << std::flush;
    }

    void BenchProgress::tick()
    {
        if (terminal_ && std::chrono::duration<double>(Clock::now() - drawn_).count() >= 1.0)
            draw();
    }

    void BenchProgress::draw()
    {
        if (out_ == nullptr || total_ == 0)
            return;
        const int bucket = static_cast<int>(done_ * kLineBuckets / total_);
        if (!terminal_ && done_ > 0 && bucket == lastBucket_ && done_ < total_)
            return;
        if (!terminal_ && done_ == 0)
            return;
        lastBucket_ = bucket;
        drawn_ = Clock::now();
        const double elapsed = std::chrono::duration<double>(drawn_ - started_).count();
        const int filled = static_cast<int>(done_ * kBarWidth / total_);
        std::string line = "twinmcs bench: [" + std::string(static_cast<std::size_t>(filled), '#') +
                           std::string(static_cast<std::size_t>(kBarWidth - filled), '.') + "] " +
                           std::to_string(done_) + "/" + std::to_string(total_) + " runs, " + std::to_string(failed_) +
                           " failed, " + clockText(elapsed) + " elapsed";
        if (done_ > 0 && done_ < total_)
            line += ", ETA " + clockText(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_));
        if (terminal_)
        {
            const std::size_t width = line.size();
            line.append(previousWidth_ > width ? previousWidth_ - width : 0, ' ');
            previousWidth_ = width;
            *out_ << '\r' << line << (done_ == total_ ? "\n" : "") << std::flush;
        }
        else
            *out_ << line << "\n" << std::flush;
    }
}  // namespace twinmcs
