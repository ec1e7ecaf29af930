// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"
#include "CommandLine.h"
#include "Commands.h"
#include "EndpointCheck.h"

#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/io/ScenarioWriter.h>
#include <twinmcs/worlds/WorldGenerator.h>

#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <iostream>

namespace twinmcs
{
    namespace po = boost::program_options;

    int runGenerateCommand(const std::vector<std::string> &args)
    {
        std::string kinds;
        for (const std::string &k : worldKinds())
            kinds += (kinds.empty() ? "" : ", ") + k;
        CommandLine line("twinmcs generate KIND [--seed N] [options] --out SCENARIO.yaml",
                         "Writes a generated world (docs/scenarios.md, \"Generating worlds\"); KIND is one of\n" +
                             kinds +
                             ". The same command line gives the same file. Every start and goal is checked\n"
                             "to be valid first. Exit status: 0 written, 1 a start or goal is not valid (nothing is\n"
                             "written), 2 bad command line.");
        std::string kind, outPath, seed, obstacles, pairs, query, columns, rows;
        line.operand("KIND", kind, "the kind of world: " + kinds);
        line.options()("seed", po::value(&seed)->default_value("1")->value_name("N"),
                       "random seed (paper, circles, maze, scale)")(
            "obstacles", po::value(&obstacles)->value_name("N"), "number of obstacles (paper 8-15, circles, scale)")(
            "pairs", po::value(&pairs)->value_name("P"), "number of pairs (cup, utrap, door: 1 or 2; scale)")(
            "moving", "some obstacles move (paper)")("query", po::value(&query)->value_name("Q"),
                                                      "which query on the circle field, 1 to 3 (circles)")(
            "columns", po::value(&columns)->value_name("C"), "maze columns (maze)")(
            "rows", po::value(&rows)->value_name("R"), "maze rows (maze)")(
            "out", po::value(&outPath)->required()->value_name("SCENARIO.yaml"),
            "scenario file to write; - writes standard output");
        WorldRequest request;
        try
        {
            if (!line.parse(args))
                return kExitOk;
            request.kind = kind;
            request.seed = nonNegativeInteger("seed", seed);
            request.moving = line.values().count("moving") > 0;
            const std::vector<std::pair<const char *, std::optional<std::size_t> *>> numbers{
                {"obstacles", &request.obstacles}, {"pairs", &request.pairs}, {"query", &request.query},
                {"columns", &request.columns}, {"rows", &request.rows}};
            const std::vector<const std::string *> texts{&obstacles, &pairs, &query, &columns, &rows};
            for (std::size_t k = 0; k < numbers.size(); ++k)
                if (line.given(numbers[k].first))
                    *numbers[k].second = static_cast<std::size_t>(nonNegativeInteger(numbers[k].first, *texts[k]));
            if (outPath != kStandardStream)
                checkOutputPath("out", outPath);
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs generate: " << e.what() << "\n";
            return kExitUsage;
        }
        std::string file;
        try
        {
            const GeneratedWorld world = generateWorld(request);
            file = worldFileText(world, generateCommand(request));
            // The file must read back as the generated world, and its starts and goals must be valid.
            const Scenario loaded = parseScenario(file, world.fileName);
            if (writeScenarioYaml(loaded) != writeScenarioYaml(world.scenario))
                throw ompl::Exception(world.fileName + " does not read back the same");
            const std::string problem = invalidEndpoint(loaded);
            if (!problem.empty())
            {
                std::cerr << "twinmcs generate: " << world.fileName << ": " << problem << "; nothing written\n";
                return kExitFailure;
            }
        }
        catch (const ScenarioError &e)
        {
            std::cerr << "twinmcs generate: the generated world does not load: " << e.what() << "\n";
            return kExitFailure;
        }
        catch (const ompl::Exception &e)
        {
            std::cerr << "twinmcs generate: " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const std::runtime_error &e)
        {
            std::cerr << "twinmcs generate: " << e.what() << "\n";
            return kExitFailure;
        }
        try
        {
            if (outPath == kStandardStream)
            {
                if (!writeStandardOutput(file))
                    throw ompl::Exception(std::string(kStdoutName) + ": cannot write");
            }
            else
                writeFileAtomically(outPath, file, "twinmcs generate");
        }
        catch (const std::exception &e)
        {
            std::cerr << "twinmcs generate: " << e.what() << "\n";
            return kExitFailure;
        }
        return kExitOk;
    }
}  // namespace twinmcs
