// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>

#include <boost/program_options/errors.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace twinmcs
{
    namespace fs = std::filesystem;
    namespace po = boost::program_options;

    std::string inputName(const std::string &path)
    {
        return path == kStandardStream ? kStdinName : path;
    }

    void checkOneStandardInput(const std::vector<std::pair<std::string, std::string>> &inputs)
    {
        std::vector<std::string> fromStdin;
        for (const auto &[what, path] : inputs)
            if (path == kStandardStream)
                fromStdin.push_back(what);
        if (fromStdin.size() > 1)
            throw po::error("standard input can be read only once: " + fromStdin[0] + " and " + fromStdin[1] +
                            " are both '-'");
    }

    void checkOutputPath(const std::string &option, const std::string &path)
    {
        const std::string given = "--" + option + " '" + path + "'";
        if (path.empty())
            throw po::error("--" + option + " needs a file name");
        std::error_code ec;
        if (fs::is_directory(path, ec))
            throw po::error(given + " is a directory; give a file name");
        const fs::path parent = fs::path(path).parent_path();
        const std::string directory = parent.empty() ? "." : parent.string();
        if (!fs::exists(directory, ec))
            throw po::error(given + ": the directory '" + directory + "' does not exist");
        if (!fs::is_directory(directory, ec))
            throw po::error(given + ": '" + directory + "' is not a directory");
        if (::access(directory.c_str(), W_OK | X_OK) != 0)
            throw po::error(given + ": cannot write in the directory '" + directory + "': " + std::strerror(errno));
    }

    Scenario readScenarioInput(const std::string &path)
    {
        if (path == kStandardStream)
            return readScenario(std::cin, kStdinName);
        return loadScenario(path);
    }

    Plan readPlanInput(const std::string &path)
    {
        if (path == kStandardStream)
            return readPlan(std::cin, kStdinName);
        return readPlanFile(path);
    }

    bool writeStandardOutput(const std::string &bytes)
    {
        std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::cout.flush();
        return static_cast<bool>(std::cout);
    }
}  // namespace twinmcs
