// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_run_table_reader
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/RunTable.h>
#include <twinmcs/bench/RunTableReader.h>
#include <twinmcs/io/InputError.h>

using namespace twinmcs;

namespace
{
    const TestScenario kOpen{"open", 0, false};
    const TestScenario kMoving{"moving", 3, true};

    std::vector<RunRecord> someRecords()
    {
        std::vector<RunRecord> records;
        records.push_back(makeRecord(kOpen, "rrtconnect", 1, RunStatus::Exact,
                                     {pairOf("pair1", 516.2137, 3, 1, 0.1), pairOf("pair, \"two\"", 1.0 / 3.0, 4, 0, -2.5)},
                                     0.123456789));
        records.push_back(makeRecord(kOpen, "rrtconnect", 2, RunStatus::Timeout, {}, 5.0000001));
        RunOutcome crash = records.back().outcome();
        crash.status = RunStatus::Crash;
        crash.exitCode.reset();
        crash.signal = 11;
        crash.memoryMb.reset();
        crash.message = "ended by signal 11, \"quoted\",\nand a second line";
        records.emplace_back(makeRecord(kMoving, "twin-mcs", 7, RunStatus::Crash, {}).spec(), crash);
        RunOutcome exact = records.front().outcome();
        exact.firstExactTime = 0.01;
        exact.finalTime = 0.1 + 0.2;
        exact.fitnessEvaluations = 123456789012ULL;
        records.emplace_back(makeRecord(kMoving, "twin-mcs", 8, RunStatus::Exact, {}).spec(), exact);
        return records;
    }

    std::vector<RunSpec> specsOf(const std::vector<RunRecord> &records)
    {
        std::vector<RunSpec> specs;
        for (const RunRecord &r : records)
            specs.push_back(r.spec());
        return specs;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_table_read_back_is_written_the_same)
{
    const std::vector<RunRecord> records = someRecords();
    const std::string csv = RunTable(records, 2).csv();
    const std::vector<RunRecord> read = RunTableReader(specsOf(records)).read(csv, "runs.csv", false);
    BOOST_TEST_REQUIRE(read.size() == records.size());
    BOOST_TEST(RunTable(read, 2).csv() == csv);
    BOOST_TEST(read[0].outcome().pairs[1].name == "pair, \"two\"");
    BOOST_TEST(read[0].outcome().planningTime == 0.123456789);
    BOOST_TEST(read[2].outcome().message == "ended by signal 11, \"quoted\",\nand a second line");
    BOOST_TEST(!read[2].outcome().exitCode.has_value());
    BOOST_TEST(read[3].outcome().fitnessEvaluations.value_or(0) == 123456789012ULL);
    BOOST_TEST(read[3].outcome().finalTime.value_or(0.0) == 0.1 + 0.2);
}

BOOST_AUTO_TEST_CASE(a_row_cut_short_is_left_out_only_when_allowed)
{
    const std::vector<RunRecord> records = someRecords();
    const std::string csv = RunTable(records, 2).csv();
    const std::string cut = csv.substr(0, csv.size() - 10);
    const RunTableReader reader(specsOf(records));
    BOOST_TEST(reader.read(cut, "journal.csv", true).size() == records.size() - 1);
    BOOST_CHECK_THROW(reader.read(cut, "journal.csv", false), InputError);
    BOOST_TEST(reader.read(csv.substr(0, csv.find('\n') + 1), "journal.csv", true).empty());
}

BOOST_AUTO_TEST_CASE(rows_that_are_not_runs_of_the_matrix_are_refused_naming_them)
{
    const std::vector<RunRecord> records = someRecords();
    const std::string csv = RunTable(records, 2).csv();
    const auto refusal = [&](const std::vector<RunSpec> &matrix, const std::string &text) {
        try
        {
            RunTableReader(matrix).read(text, "shard/journal.csv", false);
        }
        catch (const InputError &e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    std::vector<RunSpec> fewer = specsOf(records);
    fewer.pop_back();
    BOOST_TEST(refusal(fewer, csv) == "shard/journal.csv: row 4: run moving__twin-mcs__seed8 is not in the run matrix");
    std::vector<RunSpec> longer = specsOf(records);
    longer[1].timeLimit = 6.0;
    BOOST_TEST(refusal(longer, csv) ==
               "shard/journal.csv: open__rrtconnect__seed2.time_limit: is '5' but '6' in the run matrix");
    const std::string twice = csv + csv.substr(csv.find('\n') + 1);
    BOOST_TEST(refusal(specsOf(records), twice).find("run open__rrtconnect__seed1 is given twice") != std::string::npos);
    std::string badNumber = csv;
    badNumber.replace(badNumber.find("0.123456789"), 11, "0.12x");
    BOOST_TEST(refusal(specsOf(records), badNumber) ==
               "shard/journal.csv: open__rrtconnect__seed1.planning_time: must be a number, got '0.12x'");
}
