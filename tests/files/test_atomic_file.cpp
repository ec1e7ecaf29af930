// SPDX-License-Identifier: BSD-3-Clause
// writeFileAtomically (twinmcs/files/AtomicFile.h) leaves a file either as it was or with all of its new content. A
// child process writes with the fault injected between writing the temporary file and renaming it
// (TWINMCS_FAULT_BEFORE_RENAME): it is killed there, and the old content must be intact, the complete new
// content in the temporary file beside it. The command-level checks are in tests/cli/test_atomic_outputs.cpp.
#define BOOST_TEST_MODULE atomic_file
#include <boost/test/unit_test.hpp>

#include "../TestText.h"

#include <twinmcs/files/AtomicFile.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace twinmcs;
namespace fs = std::filesystem;

namespace
{
    fs::path scratch()
    {
        const fs::path dir = fs::temp_directory_path() / ("twinmcs-atomic-file-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::vector<fs::path> filesIn(const fs::path &dir)
    {
        std::vector<fs::path> out;
        for (const auto &entry : fs::directory_iterator(dir))
            out.push_back(entry.path());
        return out;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_write_killed_before_the_rename_leaves_the_old_file)
{
    const fs::path dir = scratch();
    const fs::path target = dir / "out.txt";
    std::ofstream(target) << "old content\n";
    const std::string fresh(100000, 'n');
    const pid_t child = ::fork();
    BOOST_TEST_REQUIRE(child >= 0);
    if (child == 0)
    {
        ::setenv("TWINMCS_FAULT_BEFORE_RENAME", "out.txt", 1);
        try
        {
            writeFileAtomically(target.string(), fresh, "test");
        }
        catch (...)
        {
            ::_exit(3);
        }
        ::_exit(0);
    }
    int status = 0;
    BOOST_TEST_REQUIRE(::waitpid(child, &status, 0) == child);
    // The fault fired (the write got as far as the rename) ...
    BOOST_TEST_REQUIRE(WIFSIGNALED(status));
    BOOST_TEST(WTERMSIG(status) == SIGKILL);
    // ... and the old file is as it was, the new content complete in the one temporary file beside it.
    BOOST_TEST(slurpFile(target.string()) == "old content\n");
    const std::vector<fs::path> files = filesIn(dir);
    BOOST_TEST_REQUIRE(files.size() == 2u);
    const fs::path temp = files[0] == target ? files[1] : files[0];
    BOOST_TEST(temp.filename().string().rfind(".out.txt.tmp.", 0) == 0u, temp);
    BOOST_TEST(slurpFile(temp.string()) == fresh);
    fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_complete_write_replaces_the_file_and_leaves_nothing_else)
{
    const fs::path dir = scratch();
    const fs::path target = dir / "out.txt";
    std::ofstream(target) << "old content\n";
    writeFileAtomically(target.string(), "new content\n", "test");
    BOOST_TEST(slurpFile(target.string()) == "new content\n");
    BOOST_TEST(filesIn(dir).size() == 1u);
    fs::remove_all(dir);
}
