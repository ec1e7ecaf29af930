// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/io/PlanError.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/render/AnimatedSvg.h>
#include <twinmcs/render/HtmlViewer.h>
#include <twinmcs/render/Renderer.h>

#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

namespace twinmcs
{
    namespace po = boost::program_options;

    namespace
    {
        // The ending of the file name of `path` in lower case (".png"), or "" if it has none.
        std::string endingOf(const std::string &path)
        {
            const std::size_t slash = path.rfind('/');
            const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
            const std::size_t dot = base.rfind('.');
            if (dot == std::string::npos)
                return "";
            std::string ending = base.substr(dot);
            std::transform(ending.begin(), ending.end(), ending.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return ending;
        }

        std::string text(double value)
        {
            std::ostringstream out;
            out << value;
            return out.str();
        }

        const char *nameOf(ImageFormat format)
        {
            return format == ImageFormat::Png ? "png" : "svg";
        }

        // The format of the image: --format, required for --out -, else --out's ending (which --format, if
        // given, must agree with).
        ImageFormat imageFormat(const std::string &outPath, const std::string &format, bool formatGiven)
        {
            std::optional<ImageFormat> chosen;
            if (formatGiven)
            {
                if (format != "png" && format != "svg")
                    throw po::error("--format must be png or svg, got '" + format + "'");
                chosen = format == "png" ? ImageFormat::Png : ImageFormat::Svg;
            }
            if (outPath == kStandardStream)
            {
                if (!chosen)
                    throw po::error("--out - writes to standard output: give --format png or --format svg");
                return *chosen;
            }
            const std::string ending = endingOf(outPath);
            if (ending != ".png" && ending != ".svg")
                throw po::error("--out must end in .png or .svg, got '" + outPath + "'");
            const ImageFormat byEnding = ending == ".png" ? ImageFormat::Png : ImageFormat::Svg;
            if (chosen && *chosen != byEnding)
                throw po::error(std::string("--format ") + nameOf(*chosen) + " does not match --out '" + outPath +
                                "'");
            return byEnding;
        }

        // The checks of --animate, --fps, --speed and --frames against each other and the other options.
        void checkMotionOptions(const CommandLine &line, const std::string &planPath, const std::string &outPath,
                                ImageFormat format, bool animate, const AnimationOptions &animation, int frames)
        {
            const bool framed = line.given("frames");
            const bool toStdout = outPath == kStandardStream;
            if (animate && framed)
                throw po::error("--animate and --frames cannot be used together (one SVG or a series of PNGs)");
            for (const char *option : {"fps", "speed"})
                if (line.given(option) && !animate)
                    throw po::error(std::string("--") + option + " requires --animate");
            if ((animate || framed) && line.given("time"))
                throw po::error(std::string("--time cannot be used with ") + (animate ? "--animate" : "--frames") +
                                ", which show every time");
            if ((animate || framed) && planPath.empty())
                throw po::error(std::string(animate ? "--animate" : "--frames") + " requires --plan");
            if (animate)
            {
                if (format != ImageFormat::Svg)
                    throw po::error(toStdout ? "--animate writes an SVG file: --format must be svg, got png"
                                             : "--animate writes an SVG file: --out must end in .svg, got '" +
                                                   outPath + "'");
                if (!(animation.fps > 0.0 && animation.fps <= kMaxAnimationFps))
                    throw po::error("--fps must be in (0, " + text(kMaxAnimationFps) + "], got " + text(animation.fps));
                if (!(animation.speed > 0.0 && animation.speed <= kMaxAnimationSpeed))
                    throw po::error("--speed must be in (0, " + text(kMaxAnimationSpeed) + "], got " +
                                    text(animation.speed));
            }
            if (framed)
            {
                if (frames < 1 || frames > kMaxFrames)
                    throw po::error("--frames must be 1 to " + std::to_string(kMaxFrames) + ", got " +
                                    std::to_string(frames));
                if (toStdout)
                    throw po::error("--frames writes one file per frame: --out must be DIR/prefix.png, not -");
                if (format != ImageFormat::Png)
                    throw po::error("--frames writes PNG files: --out must end in .png, got '" + outPath + "'");
            }
        }

        // --out FILE.html (or --format html): the viewer page, which takes --plan and none of the picture options.
        bool viewerRequested(const CommandLine &line, const std::string &planPath, const std::string &outPath,
                             const std::string &format)
        {
            const bool viewer = (line.given("format") && format == "html") ||
                                (outPath != kStandardStream && endingOf(outPath) == ".html");
            if (!viewer)
                return false;
            if ((line.given("format") && format != "html") ||
                (outPath != kStandardStream && endingOf(outPath) != ".html"))
                throw po::error("--format " + format + " does not match --out '" + outPath + "'");
            if (planPath.empty())
                throw po::error("--out FILE.html writes the viewer of a plan: give --plan");
            for (const char *option : {"scale", "time", "animate", "fps", "speed", "frames"})
                if (line.given(option))
                    throw po::error(std::string("--") + option +
                                    " does not apply to the viewer (--out FILE.html), which has its own controls");
            return true;
        }

        bool fitsImage(double worldLength, double scale)
        {
            const double side = std::round(worldLength * scale);
            return side >= 1.0 && side <= kMaxImageSide;
        }
    }  // namespace

    int runRenderCommand(const std::vector<std::string> &args)
    {
        CommandLine line("twinmcs render SCENARIO [--plan PLAN.json] --out FILE [options]",
                         "Draws the world, its obstacles (moving ones with their tracks) and, with a plan, every\n"
                         "pair's path, robots and stick; or, with --animate or --frames, the plan in motion.");
        std::string scenarioPath, planPath, outPath, format;
        RenderOptions renderOptions;
        AnimationOptions animation;
        bool animate = false;
        int frames = 0;
        const std::string fpsHelp = "with --animate: key frames per second of plan time (at most " +
                                    std::to_string(kMaxAnimationFrames) + " frames in all)";
        line.operand("SCENARIO", scenarioPath, "scenario file (YAML or JSON); - reads standard input");
        line.options()("plan", po::value(&planPath)->value_name("PLAN.json"),
                       "plan file whose paths to draw; - reads standard input")(
            "out", po::value(&outPath)->required()->value_name("FILE"),
            "image to write: FILE.png or FILE.svg, the viewer FILE.html, or - for standard output (with --format)")(
            "format", po::value(&format)->value_name("png|svg|html"),
            "image format: required with --out -, else taken from --out's ending")(
            "scale", po::value(&renderOptions.scale)->default_value(renderOptions.scale)->value_name("S"),
            "image pixels per world pixel")(
            "time", po::value(&renderOptions.time)->value_name("T"),
            "draw obstacles and pairs where they are at this time, s (>= 0)")(
            "animate", po::bool_switch(&animate),
            "write an animated SVG that plays the plan (needs --plan, and --out FILE.svg or --format svg)")(
            "fps", po::value(&animation.fps)->default_value(animation.fps)->value_name("F"), fpsHelp.c_str())(
            "speed", po::value(&animation.speed)->default_value(animation.speed)->value_name("X"),
            "with --animate: playback speed (plan seconds per second)")(
            "frames", po::value(&frames)->value_name("N"),
            "write N PNG frames DIR/prefix-0000.png ... over the plan (needs --plan and --out DIR/prefix.png)");
        ImageFormat imageFormatChosen = ImageFormat::Png;
        bool viewer = false;
        try
        {
            if (!line.parse(args))
                return kExitOk;
            checkOneStandardInput({{"SCENARIO", scenarioPath}, {"--plan", planPath}});
            viewer = viewerRequested(line, planPath, outPath, format);
            if (viewer)
            {
                if (outPath != kStandardStream)
                    checkOutputPath("out", outPath);
            }
            else
            {
                if (!(std::isfinite(renderOptions.scale) && renderOptions.scale > 0.0))
                    throw po::error("--scale must be positive, got " + text(renderOptions.scale));
                imageFormatChosen = imageFormat(outPath, format, line.given("format"));
                if (line.given("time") && !(std::isfinite(renderOptions.time) && renderOptions.time >= 0.0))
                    throw po::error("--time must be finite and >= 0, got " + text(renderOptions.time));
                checkMotionOptions(line, planPath, outPath, imageFormatChosen, animate, animation, frames);
                if (outPath != kStandardStream)
                    checkOutputPath("out", outPath);
            }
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
            scenario.emplace(readScenarioInput(scenarioPath));
            if (!planPath.empty())
                plan.emplace(readPlanInput(planPath));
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
        if (viewer)
        {
            try
            {
                const std::string page = writeHtmlViewer(*scenario, *plan);
                if (outPath != kStandardStream)
                    writeFileAtomically(outPath, page, "twinmcs render");
                else if (!writeStandardOutput(page))
                {
                    std::cerr << "twinmcs render: " << kStdoutName << ": cannot write\n";
                    return kExitFailure;
                }
                return kExitOk;
            }
            catch (const ModelError &e)
            {
                std::cerr << "twinmcs render: " << inputName(planPath) << ": " << e.what() << "\n";
                return kExitUsage;
            }
            catch (const ompl::Exception &e)
            {
                std::cerr << e.what() << "\n";
                return kExitFailure;
            }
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
            animation.scale = renderOptions.scale;
            const Plan *drawn = plan ? &*plan : nullptr;
            if (outPath == kStandardStream)
            {
                const std::string bytes = animate ? animatedSvg(*scenario, *plan, animation, kStdoutName)
                                                  : drawScenario(*scenario, drawn, imageFormatChosen, renderOptions,
                                                                 kStdoutName);
                if (!writeStandardOutput(bytes))
                {
                    std::cerr << "twinmcs render: " << kStdoutName << ": cannot write\n";
                    return kExitFailure;
                }
            }
            else if (animate)
                renderAnimatedSvg(*scenario, *plan, outPath, animation);
            else if (line.given("frames"))
                renderFrames(*scenario, *plan, outPath, frames, renderOptions);
            else
                renderScenario(*scenario, drawn, outPath, renderOptions);
        }
        catch (const ModelError &e)
        {
            // A plan the renderer cannot interpolate (times out of order): bad input.
            std::cerr << "twinmcs render: " << inputName(planPath) << ": " << e.what() << "\n";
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
