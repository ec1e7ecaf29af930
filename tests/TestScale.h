// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>

// Shared by the tests that repeat random trials: how many of them to run.
namespace twinmcs_test
{
    /**
     * TWINMCS_TEST_SCALE in (0, 1] when it is set (the sanitizer suite, scripts/test-asan.sh, sets it), else 1:
     * the fraction of its random trials a test runs.
     */
    inline double testScale()
    {
        const char *text = std::getenv("TWINMCS_TEST_SCALE");
        const double scale = text != nullptr ? std::atof(text) : 1.0;
        return scale > 0.0 && scale < 1.0 ? scale : 1.0;
    }

    /** `trials` scaled by testScale(), at least `floor` (and never more than `trials`). */
    inline std::size_t scaledTrials(std::size_t trials, std::size_t floor)
    {
        const auto scaled = static_cast<std::size_t>(static_cast<double>(trials) * testScale());
        return std::min(trials, std::max(floor, scaled));
    }
}  // namespace twinmcs_test
