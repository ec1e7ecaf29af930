// SPDX-License-Identifier: BSD-3-Clause
#include "RenderSupport.h"

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/NumberText.h>
#include <twinmcs/render/Renderer.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace twinmcs::detail
{
    std::vector<PlannedPair> plannedPairs(const Scenario &scenario, const Plan *plan)
    {
        std::vector<PlannedPair> result;
        if (plan == nullptr)
            return result;
        std::size_t extra = scenario.pairs().size();
        for (std::size_t k = 0; k < plan->pairs.size(); ++k)
        {
            const PlanPair &pair = plan->pairs[k];
            const auto spec = std::find_if(scenario.pairs().begin(), scenario.pairs().end(),
                                           [&](const PairSpec &s) { return s.name() == pair.name; });
            const std::size_t index =
                spec != scenario.pairs().end() ? std::size_t(spec - scenario.pairs().begin()) : extra++;
            try
            {
                result.push_back({pair.name, pairColour(index), PairTrajectory(pair.waypoints)});
            }
            catch (const ModelError &e)
            {
                throw ModelError("pairs[" + std::to_string(k) + "].waypoints", e.reason());
            }
        }
        return result;
    }

    bool planHasPair(const Plan *plan, const std::string &name)
    {
        return plan != nullptr && std::any_of(plan->pairs.begin(), plan->pairs.end(),
                                              [&](const PlanPair &p) { return p.name == name; });
    }

    double displayDuration(const std::vector<PlannedPair> &planned)
    {
        double duration = 0.0;
        for (const PlannedPair &pair : planned)
            duration = std::max(duration, pair.trajectory.endTime());
        return duration > 0.0 ? duration : kDefaultTrackDuration;
    }

    std::array<Vec2, 4> stickCorners(const PairPose &pose, double width)
    {
        const Vec2 a = 0.5 * pose.separation * pose.axis();
        const Vec2 n = 0.5 * width * Vec2(-pose.axis().y(), pose.axis().x());
        return {pose.center - a - n, pose.center + a - n, pose.center + a + n, pose.center - a + n};
    }

    std::string printfNumber(const char *format, double value)
    {
        char text[64];
        std::snprintf(text, sizeof text, format, value);
        return text;
    }

    ImageFormat imageFormatOf(const std::string &path)
    {
        const std::size_t slash = path.rfind('/');
        const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
        const std::size_t dot = base.rfind('.');
        if (dot == std::string::npos)
            throw ompl::Exception(path + ": the file name has no ending; use \".png\" or \".svg\"");
        const std::string ending = base.substr(dot);
        std::string lower = ending;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower == ".png")
            return ImageFormat::Png;
        if (lower == ".svg")
            return ImageFormat::Svg;
        throw ompl::Exception(path + ": unsupported ending \"" + ending + "\"; use \".png\" or \".svg\"");
    }

    int imageSide(double worldLength, double scale, const char *what)
    {
        const double side = std::round(worldLength * scale);
        if (!(side >= 1.0 && side <= kMaxImageSide))
            throw ompl::Exception(std::string("the image ") + what + " would be " + formatNumber(side) +
                                  " px; it must be 1 to " + std::to_string(kMaxImageSide) + " (change the scale)");
        return static_cast<int>(side);
    }
}  // namespace twinmcs::detail
