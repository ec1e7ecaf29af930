// SPDX-License-Identifier: BSD-3-Clause
// The programs outside twinmcs that some tests run. scripts/install-deps.sh installs them; a test that needs one
// fails where it is missing, so that a machine without it cannot pass the test without checking anything.
#pragma once

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <string>

namespace twinmcs
{
    /**
     * The path of OMPL's ompl_benchmark_statistics (Debian package ompl-demos), which loads benchmark logs into
     * an SQLite database. Fails the calling test case (BOOST_TEST_REQUIRE) if it is not installed.
     */
    inline std::string omplBenchmarkStatistics()
    {
        const std::string path = "/usr/bin/ompl_benchmark_statistics";
        BOOST_TEST_REQUIRE(std::filesystem::exists(path),
                           path << " is missing: install the Debian package ompl-demos (scripts/install-deps.sh)");
        return path;
    }

    /**
     * The path of Debian's headless-capable Chromium (package chromium), which the viewer tests open HTML files
     * with. Fails the calling test case (BOOST_TEST_REQUIRE) if it is not installed.
     */
    inline std::string chromiumBrowser()
    {
        const std::string path = "/usr/bin/chromium";
        BOOST_TEST_REQUIRE(std::filesystem::exists(path),
                           path << " is missing: install the Debian package chromium (scripts/install-deps.sh)");
        return path;
    }
}  // namespace twinmcs
