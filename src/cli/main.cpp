// SPDX-License-Identifier: BSD-3-Clause
// twinmcs: the command-line tool over scenario files and plan files (FORMATS.md section 3).
#include "Commands.h"

#include <twinmcs/model/Version.h>

#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace
{
    namespace po = boost::program_options;

    const char *const kUsage =
        "usage: twinmcs [--help] [--version] <command> [options]\n"
        "commands:\n"
        "  plan SCENARIO --planner NAME [--seed N] [--time-limit S] [--out PLAN.json] [--param KEY=VALUE ...]\n"
        "       [--no-simplify] [--iterations N] [--verbose]\n"
        "  validate SCENARIO PLAN.json\n"
        "  planners\n"
        "  render SCENARIO [--plan PLAN.json] --out FILE.png|FILE.svg|FILE.html|- [--format png|svg|html] [--scale S]\n"
        "         [--time T] [--animate [--fps F] [--speed X]] [--frames N]\n"
        "  bench --scenarios FILE... --planners NAME,NAME... [--seeds N] [--time-limit S] [--jobs J]\n"
        "        [--param [PLANNER:]KEY=VALUE ...] [--iterations N] [--memory-limit MB] [--kill-after S]\n"
        "        [--shard K/N] [--seed-offset S] [--resume | --force] --out DIR\n"
        "  bench-merge DIR... --out DIR [--force]\n"
        "  import-map MAP.yaml --pair SX,SY,SH,GX,GY,GH [--pair ...] --out SCENARIO.yaml [--unknown occupied|free]\n"
        "             [--robot-radius M] [--stick-length M] [--stick-width M] [--max-speed M/S] [--name NAME]\n"
        "  generate KIND [--seed N] [--obstacles N] [--pairs P] [--moving] [--query Q] [--columns C] [--rows R]\n"
        "           --out SCENARIO.yaml\n"
        "SCENARIO and PLAN.json may be - (standard input, once per command); plan --out - and render --out -\n"
        "write to standard output.\n"
        "Run 'twinmcs <command> --help' for the options of a command.\n";
}  // namespace

int main(int argc, char **argv)
{
    // The options before the command word are the tool's own; the command parses the rest.
    int first = 1;
    while (first < argc && argv[first][0] == '-')
        ++first;
    po::options_description options;
    options.add_options()("help,h", "")("version", "");
    po::variables_map vm;
    try
    {
        po::store(po::command_line_parser(std::vector<std::string>(argv + 1, argv + first))
                      .options(options)
                      .positional(po::positional_options_description())
                      .run(),
                  vm);
    }
    catch (const po::error &e)
    {
        std::cerr << "twinmcs: " << e.what() << "\n" << kUsage;
        return twinmcs::kExitUsage;
    }
    if (vm.count("version"))
    {
        std::cout << "twinmcs " << twinmcs::version() << "\n";
        return twinmcs::kExitOk;
    }
    if (vm.count("help"))
    {
        std::cout << kUsage;
        return twinmcs::kExitOk;
    }
    if (first == argc)
    {
        std::cerr << kUsage;
        return twinmcs::kExitUsage;
    }
    const std::string command = argv[first];
    const std::vector<std::string> args(argv + first + 1, argv + argc);
    if (command == "plan")
        return twinmcs::runPlanCommand(args);
    if (command == "validate")
        return twinmcs::runValidateCommand(args);
    if (command == "planners")
        return twinmcs::runPlannersCommand(args);
    if (command == "render")
        return twinmcs::runRenderCommand(args);
    if (command == "bench")
        return twinmcs::runBenchCommand(args);
    if (command == "import-map")
        return twinmcs::runImportMapCommand(args);
    if (command == "generate")
        return twinmcs::runGenerateCommand(args);
    if (command == "bench-merge")
        return twinmcs::runBenchMergeCommand(args);
    if (command == "help")
    {
        std::cout << kUsage;
        return twinmcs::kExitOk;
    }
    std::cerr << "twinmcs: unknown command '" << command << "'\n" << kUsage;
    return twinmcs::kExitUsage;
}
