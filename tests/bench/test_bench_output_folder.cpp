// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_output_folder
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/BenchOutputFolder.h>

#include <ompl/util/Exception.h>

#include <filesystem>
#include <fstream>

using namespace twinmcs;
namespace fs = std::filesystem;

namespace
{
    void touch(const TempDir &dir, const std::string &file)
    {
        fs::create_directories(fs::path(dir.file(file)).parent_path());
        std::ofstream(dir.file(file)) << "x";
    }

    // What an earlier bench leaves, and what someone else put beside it ("mine" a folder, the others files).
    const std::vector<std::string> kOwned = {
        ".runs.csv.tmp.4242.0",
        "benchmark.log",
        "experiments/.open.log.tmp.17.3",
        "experiments/open.log",
        "experiments/paper-static-8.log",
        "fig01-path-static.png",
        "fig10-performance-dynamic.png",
        "logs/open__rrtconnect__seed1.log",
        "logs/paper-static-8__twin-mcs__seed12.log",
        "plans/.open__rrtconnect__seed2.json.tmp.99.0",
        "plans/open__rrtconnect__seed1.json",
        "report.md",
        "runs.csv"};
    const std::vector<std::string> kForeign = {
        ".runs.csv.swp",
        "experiments/notes.txt",
        "fig11-path-static.png",
        "logs/keep.txt",
        "logs/open.log",
        "logs/open__rrtconnect__seed1.log.bak",
        "mine",
        "notes.md",
        "runs.csv.tmp.1.2"};
}  // namespace

BOOST_AUTO_TEST_CASE(a_missing_or_empty_folder_is_empty)
{
    const TempDir dir("bench-folder");
    BOOST_TEST(BenchOutputFolder(dir.file("missing")).empty());
    BOOST_TEST(BenchOutputFolder(dir.path()).empty());
    BOOST_TEST(BenchOutputFolder(dir.file("missing")).removeOwned() == 0u);
    touch(dir, "file");
    BOOST_TEST(!BenchOutputFolder(dir.path()).empty());
    BOOST_CHECK_THROW(BenchOutputFolder(dir.file("file")).empty(), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(only_what_the_bench_writes_is_owned_and_removed)
{
    const TempDir dir("bench-folder");
    for (const std::string &file : kOwned)
        touch(dir, file);
    for (const std::string &file : kForeign)
        if (file != "mine")
            touch(dir, file);
    // A folder of someone else's, with a name inside that the bench would own in its own plans/.
    touch(dir, "mine/plans/open__rrtconnect__seed1.json");

    const BenchOutputFolder folder(dir.path());
    BOOST_TEST(!folder.empty());
    BOOST_TEST(folder.ownedEntries() == kOwned, boost::test_tools::per_element());
    BOOST_TEST(folder.foreignEntries() == kForeign, boost::test_tools::per_element());

    BOOST_TEST(folder.removeOwned() == kOwned.size());
    for (const std::string &file : kOwned)
        BOOST_TEST(!fs::exists(dir.file(file)), file);
    for (const std::string &file : kForeign)
        BOOST_TEST(fs::exists(dir.file(file)), file);
    BOOST_TEST(fs::exists(dir.file("mine/plans/open__rrtconnect__seed1.json")));
    // Subfolders that still hold something stay; plans/ held only the bench's files and is gone.
    BOOST_TEST(fs::is_directory(dir.file("logs")));
    BOOST_TEST(!fs::exists(dir.file("plans")));
    BOOST_TEST(folder.ownedEntries().empty());
}

BOOST_AUTO_TEST_CASE(a_name_of_the_bench_of_the_wrong_kind_is_refused_before_anything_is_removed)
{
    for (const std::string conflict : {"logs", "runs.csv"})
    {
        const TempDir dir("bench-folder");
        touch(dir, "report.md");
        touch(dir, "plans/open__rrt__seed1.json");
        if (conflict == "logs")
            touch(dir, "logs");
        else
            fs::create_directories(dir.file("runs.csv"));
        const BenchOutputFolder folder(dir.path());
        BOOST_CHECK_THROW(folder.removeOwned(), ompl::Exception);
        BOOST_TEST(fs::exists(dir.file("report.md")), conflict);
        BOOST_TEST(fs::exists(dir.file("plans/open__rrt__seed1.json")), conflict);
    }
}

BOOST_AUTO_TEST_CASE(the_owned_names_are_the_benchs)
{
    const std::vector<std::string> files = BenchOutputFolder::ownedFiles();
    // 13 of the first format, then bench.json and journal.csv (FORMATS.md section 4).
    BOOST_TEST(files.size() == 15u);
    BOOST_TEST(files[13] == "bench.json");
    BOOST_TEST(files[14] == "journal.csv");
    BOOST_TEST(files[0] == "benchmark.log");
    BOOST_TEST(files[3] == "fig01-path-static.png");
    BOOST_TEST(files[12] == "fig10-performance-dynamic.png");
    BOOST_TEST(BenchOutputFolder::ownedFolders() == (std::vector<std::string>{"experiments", "logs", "plans"}),
               boost::test_tools::per_element());
}
