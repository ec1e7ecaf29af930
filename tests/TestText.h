// SPDX-License-Identifier: BSD-3-Clause
// Text helpers shared by the tests that read what the tool writes: whole files, lines and cells, the names in a
// folder, and the first line of a shell command's output.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace twinmcs
{
    /** The whole content of a file ("" if it does not exist). */
    inline std::string slurpFile(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** `text` cut at each `separator` (a trailing separator gives no empty last part). */
    inline std::vector<std::string> splitText(const std::string &text, char separator)
    {
        std::vector<std::string> parts;
        std::stringstream in(text);
        for (std::string part; std::getline(in, part, separator);)
            parts.push_back(part);
        return parts;
    }

    /** The names in `directory`, sorted; empty if it does not exist. */
    inline std::vector<std::string> namesIn(const std::string &directory)
    {
        std::vector<std::string> names;
        if (std::filesystem::exists(directory))
            for (const std::filesystem::directory_entry &entry : std::filesystem::directory_iterator(directory))
                names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /**
     * Runs a shell command with its output (and errors) sent to `file`, and returns the first line of it.
     * @throws std::runtime_error naming the command if it fails or writes nothing.
     */
    inline std::string firstOutputLine(const std::string &command, const std::string &file)
    {
        if (std::system((command + " > '" + file + "' 2>&1").c_str()) != 0)
            throw std::runtime_error("failed: " + command + ": " + slurpFile(file));
        const std::vector<std::string> lines = splitText(slurpFile(file), '\n');
        if (lines.empty())
            throw std::runtime_error("no output: " + command);
        return lines.front();
    }
}  // namespace twinmcs
