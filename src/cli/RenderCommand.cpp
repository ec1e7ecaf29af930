// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/io/PlanError.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/render/Renderer.h>

#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <optional>

namespace twinmcs
{
    namespace po = boost::program_options;

    namespace
    {
        bool hasImageEnding(const std::string &path)
        {
            const std::size_t slash = path.rfind('/');
            const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
            const std::size_t dot = base.rfind('.');
            if (dot == std::string::npos)
                return false;
            std::string ending = base.substr(dot);
            std::transform(ending.begin(), ending.end(), ending.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return ending == ".png" || ending == ".svg";
        }

        bool fitsImage(double worldLength, double scale)
        {
            const double side = std::round(worldLength * scale);
            return side >= 1.0 && side <= kMaxImageSide;
        }
    }  // namespace

    int runRenderCommand(const std::vector<std::string> &args)
    {
        po::options_description options("twinmcs render SCENARIO [--plan PLAN.json] --out FILE [options]");
        std::string scenarioPath, planPath, outPath;
        RenderOptions renderOptions;
        options.add_options()("help,h", "show this help")(
            "plan", po::value(&planPath), "plan file whose paths to draw")(
            "out", po::value(&outPath)->required(), "image to write: FILE.png or FILE.svg")(
            "scale", po::value(&renderOptions.scale)->default_value(renderOptions.scale),
            "image pixels per world pixel")(
            "time", po::value(&renderOptions.time),
            "draw obstacles and pairs where they are at this time, s (>= 0)");
        po::variables_map vm;
        try
        {
            if (!parseScenarioCommand(args, options, scenarioPath, vm))
                return kExitOk;
            if (!(std::isfinite(renderOptions.scale) && renderOptions.scale > 0.0))
                throw po::error("--scale must be positive, got " + std::to_string(renderOptions.scale));
            if (!hasImageEnding(outPath))
                throw po::error("--out must end in .png or .svg, got '" + outPath + "'");
            if (vm.count("time") && !(std::isfinite(renderOptions.time) && renderOptions.time >= 0.0))
                throw po::error("--time must be finite and >= 0, got " + std::to_string(renderOptions.time));
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs render: " << e.what() << "\n";
            return kExitUsage;
        }

        std::optional<Scenario> scenario;
        std::optional<Plan> plan;
        try
        {
            scenario.emplace(loadScenario(scenarioPath));
            if (!planPath.empty())
                plan.emplace(readPlanFile(planPath));
        }
        catch (const ScenarioError &e)
        {
            std::cerr << "twinmcs render: " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const PlanError &e)
        {
            std::cerr << "twinmcs render: " << e.what() << "\n";
            return kExitUsage;
        }
        if (!fitsImage(scenario->bounds().width(), renderOptions.scale) ||
            !fitsImage(scenario->bounds().height(), renderOptions.scale))
        {
            std::cerr << "twinmcs render: --scale " << renderOptions.scale << " makes an image side larger than "
                      << kMaxImageSide << " px (or smaller than 1 px)\n";
            return kExitUsage;
        }
        try
        {
            renderScenario(*scenario, plan ? &*plan : nullptr, outPath, renderOptions);
        }
        catch (const ModelError &e)
        {
            // A plan the renderer cannot interpolate (times out of order): bad input.
            std::cerr << "twinmcs render: " << planPath << ": " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const ompl::Exception &e)
        {
            std::cerr << "twinmcs render: " << e.what() << "\n";
            return kExitFailure;
        }
        return kExitOk;
    }
}  // namespace twinmcs
