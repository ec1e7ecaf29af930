// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchOutputFolder.h>

#include <twinmcs/bench/BenchFigures.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <system_error>
#include <utility>

namespace twinmcs
{
    namespace fs = std::filesystem;

    namespace
    {
        // writeFileAtomically's temporary file of `name`: ".<name>.tmp.<pid>.<n>".
        const std::string kTemporary = "(\\.tmp\\.[0-9]+\\.[0-9]+)?";

        std::string escaped(const std::string &name)
        {
            static const std::regex kSpecial(R"([.^$|()\[\]{}*+?\\])");
            return std::regex_replace(name, kSpecial, R"(\$&)");
        }

        // The names the bench writes in a subfolder of the output folder.
        const std::regex &namesIn(const std::string &folder)
        {
            static const std::string kRunId = "[A-Za-z0-9_.-]+__.+__seed[0-9]+";
            static const std::regex kExperiments("\\.?[A-Za-z0-9_.-]+\\.log" + kTemporary);
            static const std::regex kLogs("\\.?" + kRunId + "\\.log" + kTemporary);
            static const std::regex kPlans("\\.?" + kRunId + "\\.json" + kTemporary);
            return folder == "experiments" ? kExperiments : folder == "logs" ? kLogs : kPlans;
        }

        // True for a name that is the file itself or, with a leading dot, its temporary file.
        bool isOwnedName(const std::string &name, const std::regex &pattern)
        {
            static const std::regex kTemporarySuffix("\\.tmp\\.[0-9]+\\.[0-9]+$");
            return std::regex_match(name, pattern) &&
                   (name.front() == '.') == std::regex_search(name, kTemporarySuffix);
        }

        const std::regex &topLevelNames()
        {
            static const std::regex pattern = [] {
                std::string alternatives;
                for (const std::string &file : BenchOutputFolder::ownedFiles())
                    alternatives += (alternatives.empty() ? "" : "|") + escaped(file);
                return std::regex("\\.?(" + alternatives + ")" + kTemporary);
            }();
            return pattern;
        }

        bool isFileOrLink(const fs::file_status &status)
        {
            return fs::is_regular_file(status) || fs::is_symlink(status);
        }

        std::vector<fs::directory_entry> entriesOf(const fs::path &folder)
        {
            std::error_code error;
            std::vector<fs::directory_entry> entries;
            for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
                entries.push_back(*it);
            if (error)
                throw ompl::Exception("cannot read " + folder.string() + ": " + error.message());
            return entries;
        }

        bool isOwnedFolder(const std::string &name)
        {
            const std::vector<std::string> folders = BenchOutputFolder::ownedFolders();
            return std::find(folders.begin(), folders.end(), name) != folders.end();
        }

        // Every entry of `root` and of its owned subfolders, relative to `root`, with whether the bench owns it.
        // Owned subfolders that are real folders are walked, not listed.
        std::vector<std::pair<std::string, bool>> classify(const fs::path &root)
        {
            std::vector<std::pair<std::string, bool>> out;
            if (!fs::exists(fs::symlink_status(root)))
                return out;
            for (const fs::directory_entry &entry : entriesOf(root))
            {
                const std::string name = entry.path().filename().string();
                const fs::file_status status = entry.symlink_status();
                if (isOwnedFolder(name) && fs::is_directory(status))
                {
                    for (const fs::directory_entry &inner : entriesOf(entry.path()))
                    {
                        const std::string innerName = inner.path().filename().string();
                        out.emplace_back(name + "/" + innerName, isFileOrLink(inner.symlink_status()) &&
                                                                    isOwnedName(innerName, namesIn(name)));
                    }
                    continue;
                }
                out.emplace_back(name, isFileOrLink(status) && isOwnedName(name, topLevelNames()));
            }
            std::sort(out.begin(), out.end());
            return out;
        }
    }  // namespace

    BenchOutputFolder::BenchOutputFolder(std::string path) : path_(std::move(path))
    {
    }

    std::vector<std::string> BenchOutputFolder::ownedFiles()
    {
        std::vector<std::string> files = {"benchmark.log", "runs.csv", "report.md"};
        for (const std::string &figure : BenchFigures::fileNames())
            files.push_back(figure);
        // What makes the folder resumable and mergeable (BenchSession), after the files of the first format.
        files.push_back("bench.json");
        files.push_back("journal.csv");
        return files;
    }

    std::vector<std::string> BenchOutputFolder::ownedFolders()
    {
        return {"experiments", "logs", "plans"};
    }

    bool BenchOutputFolder::empty() const
    {
        const fs::file_status status = fs::status(path_);
        if (!fs::exists(status))
            return true;
        if (!fs::is_directory(status))
            throw ompl::Exception(path_ + " is not a folder");
        return entriesOf(path_).empty();
    }

    std::vector<std::string> BenchOutputFolder::ownedEntries() const
    {
        std::vector<std::string> owned;
        for (const auto &[entry, isOwned] : classify(path_))
            if (isOwned)
                owned.push_back(entry);
        return owned;
    }

    std::vector<std::string> BenchOutputFolder::foreignEntries() const
    {
        std::vector<std::string> foreign;
        for (const auto &[entry, isOwned] : classify(path_))
            if (!isOwned)
                foreign.push_back(entry);
        return foreign;
    }

    std::size_t BenchOutputFolder::removeOwned() const
    {
        const fs::path root = path_;
        if (!fs::exists(fs::symlink_status(root)))
            return 0;
        for (const fs::directory_entry &entry : entriesOf(root))
        {
            const std::string name = entry.path().filename().string();
            const fs::file_status status = entry.symlink_status();
            if (isOwnedFolder(name) && !fs::is_directory(status))
                throw ompl::Exception(entry.path().string() + " is not a folder, but the bench writes its " +
                                                name + " there; move it away");
            if (std::regex_match(name, topLevelNames()) && name.front() != '.' && fs::is_directory(status))
                throw ompl::Exception(entry.path().string() + " is a folder, but the bench writes a file " +
                                                "there; move it away");
        }
        std::size_t removed = 0;
        for (const std::string &entry : ownedEntries())
        {
            std::error_code error;
            if (!fs::remove(root / entry, error) || error)
                throw ompl::Exception("cannot remove " + (root / entry).string() + ": " +
                                                (error ? error.message() : "it is gone"));
            ++removed;
        }
        for (const std::string &folder : ownedFolders())
        {
            std::error_code error;
            if (fs::is_directory(fs::symlink_status(root / folder)) && fs::is_empty(root / folder, error) && !error)
                fs::remove(root / folder, error);
        }
        return removed;
    }
}  // namespace twinmcs
