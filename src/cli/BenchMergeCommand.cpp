// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include <twinmcs/bench/BenchMerge.h>
#include <twinmcs/bench/BenchOutputFolder.h>

#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

namespace twinmcs
{
    namespace po = boost::program_options;
    namespace fs = std::filesystem;

    namespace
    {
        const char *const kUsage =
            "Usage: twinmcs bench-merge DIR... --out DIR [--force]\n"
            "\n"
            "Joins the folders of the shards of one bench ('twinmcs bench --shard K/N', each with its bench.json and\n"
            "journal.csv) into the folder the unsharded bench writes: runs.csv, report.md, benchmark.log,\n"
            "experiments/<scenario>.log, the figures, logs/ and plans/ (copied), bench.json and journal.csv; the same\n"
            "bytes as the unsharded bench of the matrix apart from timings. The shards must be of one binary and one\n"
            "run matrix, and every run of the matrix in exactly one of them; otherwise nothing is written and the\n"
            "message names the folder and the run. --out must be new or empty; --force first removes the files of\n"
            "an earlier bench from it, and nothing else.\n"
            "\n"
            "Exit status: 0 when merged, 2 for bad input or shards that do not make one bench (nothing is written),\n"
            "1 if the files cannot be written.\n";
    }  // namespace

    int runBenchMergeCommand(const std::vector<std::string> &args)
    {
        std::vector<std::string> shards;
        std::string out;
        bool force = false;
        std::optional<BenchMerge> merge;
        try
        {
            po::options_description options("Options");
            options.add_options()("help,h", "show this help")("out", po::value(&out)->required(),
                                                              "output directory: new, empty, or with --force")(
                "force", po::bool_switch(&force),
                "first remove from a non-empty --out the files an earlier bench wrote there (nothing else)");
            po::options_description hidden;
            hidden.add_options()("shards", po::value(&shards)->multitoken());
            po::options_description all;
            all.add(options).add(hidden);
            po::positional_options_description positional;
            positional.add("shards", -1);
            po::variables_map vm;
            po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
            if (vm.count("help"))
            {
                std::cout << kUsage << "\n" << options << "\n";
                return kExitOk;
            }
            po::notify(vm);
            if (shards.empty())
                throw po::error("missing DIR: give the shard folders to merge (see --help)");
            if (out.empty())
                throw po::error("--out needs a directory");
            if (fs::exists(out) && !fs::is_directory(out))
                throw po::error("--out '" + out + "' exists and is not a directory");
            for (const std::string &dir : shards)
                if (fs::exists(out) && fs::exists(dir) && fs::equivalent(dir, out))
                    throw po::error("--out '" + out + "' is one of the shard folders");
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            merge.emplace(shards);
            if (!force && !BenchOutputFolder(out).empty())
                throw po::error("--out '" + out +
                                "' is not empty; use --force to remove the files of an earlier bench from it first "
                                "(nothing else is removed)");
        }
        catch (const std::exception &e)
        {
            std::cerr << "twinmcs bench-merge: " << e.what() << "\n";
            return kExitUsage;
        }
        try
        {
            if (force)
                BenchOutputFolder(out).removeOwned();
            merge->write(out);
            const auto &records = merge->records();
            const auto successes =
                std::count_if(records.begin(), records.end(), [](const RunRecord &r) { return r.succeeded(); });
            std::cerr << "twinmcs bench-merge: " << records.size() << " runs of " << shards.size()
                      << " shard folder(s), " << successes << " succeeded; wrote " << out
                      << "/{benchmark.log,runs.csv,report.md}, experiments/, logs/ and plans/\n";
        }
        catch (const std::exception &e)
        {
            std::cerr << "twinmcs bench-merge: " << e.what() << "\n";
            return kExitFailure;
        }
        return kExitOk;
    }
}  // namespace twinmcs
