// SPDX-License-Identifier: BSD-3-Clause
// The paper's reading of the step-wise planners (reading = paper: goal_term = straight, habitat = goal,
// recovery = none, anytime = 0, step_patience = 0, skip_unchanged = 0, evaluations_per_step = 0) still
// reproduces docs/results.md: `twinmcs bench` in that reading gives, run for run, the figures of the committed
// reproduction (docs/results/static/runs.csv): the same status, fitness evaluations, and per pair the same
// path length, steps and turns.
#define BOOST_TEST_MODULE paper_reading_reproduces
#include <boost/test/unit_test.hpp>

#include "../TestText.h"
#include "CliRunner.h"

#include <boost/filesystem.hpp>

#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    using Row = std::map<std::string, std::string>;

    // runs.csv as rows keyed "scenario/planner/seed" (no field of the columns read here holds a comma).
    std::map<std::string, Row> readRuns(const std::string &path)
    {
        const std::vector<std::string> lines = splitText(CliRunner::slurp(path), '\n');
        BOOST_TEST_REQUIRE(lines.size() > 1u, path);
        const std::vector<std::string> header = splitText(lines[0], ',');
        std::map<std::string, Row> rows;
        for (std::size_t i = 1; i < lines.size(); ++i)
        {
            const std::vector<std::string> cells = splitText(lines[i], ',');
            Row row;
            for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c)
                row[header[c]] = cells[c];
            rows[row["scenario"] + "/" + row["planner"] + "/" + row["seed"]] = row;
        }
        return rows;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_stepwise_planner_reproduces_the_committed_runs)
{
    const CliRunner cli;
    const fs::path out = fs::temp_directory_path() / ("twinmcs-paper-reading-" + std::to_string(::getpid()));
    fs::remove_all(out);
    // A generous limit: these planners stop on their own long before it, so the figures do not depend on it.
    const std::string args = "bench --scenarios scenarios/paper-static-10.yaml scenarios/paper-static-15.yaml "
                             "--planners twin-mcs,cs,icfa,abco,sda --seeds 2 --time-limit 120 --jobs 2 "
                             "--param reading=paper --out '" +
                             out.string() + "'";
    BOOST_TEST_REQUIRE(cli.run(args, (out.string() + ".log")) == 0, CliRunner::slurp(out.string() + ".log"));
    const auto committed = readRuns("docs/results/static/runs.csv");
    const auto now = readRuns((out / "runs.csv").string());
    BOOST_TEST(now.size() == 2u * 5u * 2u);
    const std::vector<std::string> columns = {"status", "fitness_evaluations", "pair1_path_length", "pair1_steps",
                                              "pair1_turns", "pair2_path_length", "pair2_steps", "pair2_turns"};
    for (const auto &[key, row] : now)
    {
        const auto was = committed.find(key);
        BOOST_TEST_REQUIRE((was != committed.end()), key << " is not in the committed reproduction");
        for (const std::string &column : columns)
            BOOST_TEST(row.at(column) == was->second.at(column), key << " " << column);
    }
    boost::system::error_code ignored;
    fs::remove_all(out, ignored);
    fs::remove(out.string() + ".log", ignored);
}
