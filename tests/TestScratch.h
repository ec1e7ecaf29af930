// SPDX-License-Identifier: BSD-3-Clause
// A scratch directory for one test, shared by the tests that need one (header-only; tests only).
#pragma once

#include <boost/filesystem.hpp>

#include <string>
#include <unistd.h>

namespace twinmcs::test
{
    /**
     * A fresh, empty directory under the system's temporary directory, named after the test and this process
     * (so that two runs of the suite at once do not share it), removed with everything in it at its end.
     */
    class Scratch
    {
    public:
        explicit Scratch(const std::string &name)
          : path_(boost::filesystem::temp_directory_path() / "twinmcs-cli-tests" /
                  (name + "-" + std::to_string(::getpid())))
        {
            boost::filesystem::remove_all(path_);
            boost::filesystem::create_directories(path_);
        }
        ~Scratch()
        {
            boost::system::error_code ignored;
            boost::filesystem::remove_all(path_, ignored);
        }
        Scratch(const Scratch &) = delete;
        Scratch &operator=(const Scratch &) = delete;

        /** The path of `name` in the directory. */
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        boost::filesystem::path path_;
    };
}  // namespace twinmcs::test
