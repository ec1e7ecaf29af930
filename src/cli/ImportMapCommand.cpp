// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"
#include "CommandLine.h"
#include "Commands.h"
#include "EndpointCheck.h"

#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/io/InputError.h>
#include <twinmcs/io/OccupancyMapLoader.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/io/ScenarioWriter.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/worlds/MapImport.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace twinmcs
{
    namespace po = boost::program_options;

    namespace
    {
        /** "SX,SY,SH,GX,GY,GH" as the poses of one pair. */
        MapPairPoses pairPoses(const std::string &text)
        {
            std::vector<double> values;
            std::istringstream in(text);
            for (std::string item; std::getline(in, item, ',');)
            {
                std::size_t used = 0;
                double v = 0.0;
                try
                {
                    v = std::stod(item, &used);
                }
                catch (const std::exception &)
                {
                    used = 0;
                }
                if (used == 0 || used != item.size() || !std::isfinite(v))
                    throw po::error("--pair needs six numbers SX,SY,SH,GX,GY,GH (metres, radians), got '" + text + "'");
                values.push_back(v);
            }
            if (values.size() != 6 || (!text.empty() && text.back() == ','))
                throw po::error("--pair needs six numbers SX,SY,SH,GX,GY,GH (metres, radians), got '" + text + "'");
            return {Vec2(values[0], values[1]), values[2], Vec2(values[3], values[4]), values[5]};
        }

        /** A scenario name from the map's file name: its stem with every other character replaced by '-'. */
        std::string nameOf(const std::string &path)
        {
            std::string name = std::filesystem::path(path).stem().string();
            for (char &c : name)
                if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-')
                    c = '-';
            return name.empty() ? "map" : name;
        }

        std::string text(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }
    }  // namespace

    int runImportMapCommand(const std::vector<std::string> &args)
    {
        CommandLine line("twinmcs import-map MAP.yaml --pair SX,SY,SH,GX,GY,GH [--pair ...] --out SCENARIO.yaml",
                         "Turns a ROS map_server map (YAML + PGM or PNG) into a scenario: 1 px is one cell, the\n"
                         "obstacles are merged rectangles covering exactly the occupied cells (and the unknown ones,\n"
                         "unless --unknown free). Each --pair gives the stick centre and heading of the start and the\n"
                         "goal in the map frame (metres, radians). Exit status: 0 written, 2 bad command line or map,\n"
                         "or a start or goal that is not free (nothing is written then).");
        std::string mapPath, outPath, unknown = "occupied", name;
        std::vector<std::string> pairTexts;
        double robotRadius = 0.0, stickLength = 0.0, stickWidth = 0.0, maxSpeed = 0.0;
        line.operand("MAP.yaml", mapPath, "the map_server YAML file");
        line.options()("pair", po::value(&pairTexts)->composing()->required()->value_name("SX,SY,SH,GX,GY,GH"),
                       "a pair's start and goal: stick centres (m) and headings (rad) in the map frame (repeatable)")(
            "out", po::value(&outPath)->required()->value_name("SCENARIO.yaml"), "scenario file to write")(
            "unknown", po::value(&unknown)->default_value(unknown)->value_name("occupied|free"),
            "what unknown cells are")(
            "name", po::value(&name)->value_name("NAME"), "the scenario's name (default: the map file's stem)")(
            "robot-radius", po::value(&robotRadius)->value_name("M"), "robot radius, m (default 5 px)")(
            "stick-length", po::value(&stickLength)->value_name("M"), "stick length, m (default 20 px)")(
            "stick-width", po::value(&stickWidth)->value_name("M"), "stick width, m (default 10 px)")(
            "max-speed", po::value(&maxSpeed)->value_name("M/S"), "robot speed limit, m/s (default 20 px/s)");
        MapImportOptions options;
        try
        {
            if (!line.parse(args))
                return kExitOk;
            if (unknown != "occupied" && unknown != "free")
                throw po::error("--unknown must be occupied or free, got '" + unknown + "'");
            options.unknownOccupied = unknown == "occupied";
            for (const std::string &p : pairTexts)
                options.pairs.push_back(pairPoses(p));
            options.name = line.given("name") ? name : nameOf(mapPath);
            if (!isValidName(options.name))
                throw po::error("--name must match [A-Za-z0-9_.-]+, got '" + options.name + "'");
            if (line.given("robot-radius"))
                options.robotRadius = robotRadius;
            if (line.given("stick-length"))
                options.stickLength = stickLength;
            if (line.given("stick-width"))
                options.stickWidth = stickWidth;
            if (line.given("max-speed"))
                options.maxSpeed = maxSpeed;
            checkOutputPath("out", outPath);
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs import-map: " << e.what() << "\n";
            return kExitUsage;
        }
        try
        {
            const OccupancyMap map = loadOccupancyMap(mapPath);
            const Scenario scenario = importMap(map, options, mapPath);
            if (scenario.obstacles().size() > ScenarioLimits::maxObstacles)
                throw InputError(mapPath, "", "gives " + std::to_string(scenario.obstacles().size()) +
                                                  " rectangles; a scenario holds at most " +
                                                  std::to_string(ScenarioLimits::maxObstacles));
            const std::string problem = invalidEndpoint(scenario);
            if (!problem.empty())
                throw InputError(mapPath, "--pair", problem);
            std::string file = "# " + options.name + ": imported by `twinmcs import-map` from " +
                               std::filesystem::path(mapPath).filename().string() + ": " +
                               std::to_string(map.width()) + " x " + std::to_string(map.height()) + " cells of " +
                               text(map.resolution()) + " m (1 px = 1 cell), unknown cells " + unknown + ".\n" +
                               writeScenarioYaml(scenario);
            if (file.size() > ScenarioLimits::maxBytes)
                throw InputError(mapPath, "", "gives a scenario of " + std::to_string(file.size()) +
                                                  " bytes; a scenario file holds at most " +
                                                  std::to_string(ScenarioLimits::maxBytes));
            try
            {
                writeFileAtomically(outPath, file, "twinmcs import-map");
            }
            catch (const ompl::Exception &e)
            {
                std::cerr << e.what() << "\n";
                return kExitFailure;
            }
            std::cout << outPath << ": " << scenario.obstacles().size() << " rectangles, " << map.width() << " x "
                      << map.height() << " px, " << scenario.pairs().size() << " pair"
                      << (scenario.pairs().size() == 1 ? "" : "s") << "\n";
            return kExitOk;
        }
        catch (const InputError &e)
        {
            std::cerr << "twinmcs import-map: " << e.what() << "\n";
        }
        catch (const ModelError &e)
        {
            std::cerr << "twinmcs import-map: " << mapPath << ": " << e.what() << "\n";
        }
        return kExitUsage;
    }
}  // namespace twinmcs
