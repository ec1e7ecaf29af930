// SPDX-License-Identifier: BSD-3-Clause
// Palette, image geometry and plan helpers shared by the cairo pictures and the animated SVG (private to
// src/render), so that both draw the same colours at the same places.
#pragma once

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/model/Vec2.h>
#include <twinmcs/model/WorldBounds.h>
#include <twinmcs/render/ImageFormat.h>
#include <twinmcs/render/Palette.h>

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs::detail
{
    using Rgb = twinmcs::Rgb;

    inline constexpr double kPi = boost::math::constants::pi<double>();

    inline constexpr Rgb kBackground{1.0, 1.0, 1.0};
    inline constexpr Rgb kFrame{0.80, 0.80, 0.80};
    inline constexpr Rgb kObstacle{0.33, 0.33, 0.33};
    inline constexpr Rgb kTrack{0.55, 0.55, 0.55};
    inline constexpr Rgb kText = kTextColour;
    inline constexpr Rgb kMutedText = kMutedTextColour;
    /** The Tableau 10 palette without its grey (obstacles are grey): the pairs' colours. */
    inline constexpr std::array<Rgb, 9> kPairColours{{kTableau10[0], kTableau10[1], kTableau10[2], kTableau10[3],
                                                      kTableau10[4], kTableau10[5], kTableau10[6], kTableau10[8],
                                                      kTableau10[9]}};

    /** Line widths and marks, image px. */
    inline constexpr double kPathWidth = 1.5;
    inline constexpr double kTraceWidth = 1.0;
    inline constexpr double kMarkerWidth = 1.5;
    inline constexpr double kGhostWidth = 1.0;
    inline constexpr double kTrackWidth = 1.0;
    inline constexpr double kFrameWidth = 2.0;
    inline constexpr double kArrowLength = 8.0;

    /** A pair drawn where it is (not a start, goal or ghost): stick fill opacity, outline width (image px),
     *  and the light dot on robot i (radius as a fraction of the robot's, opacity). */
    inline constexpr double kPoseStickAlpha = 0.55;
    inline constexpr double kPoseOutlineWidth = 1.0;
    inline constexpr double kRobotDotFraction = 0.35;
    inline constexpr double kRobotDotAlpha = 0.9;

    /** How long the pictures show the obstacles move when there is no plan motion, s. */
    inline constexpr double kDefaultTrackDuration = 20.0;

    /** The colour of the pair at `index` (scenario order, then plan-only pairs). */
    inline Rgb pairColour(std::size_t index)
    {
        return kPairColours[index % kPairColours.size()];
    }

    /** `c` at 60 % brightness, for outlines. */
    inline Rgb darker(const Rgb &c)
    {
        return {0.6 * c.r, 0.6 * c.g, 0.6 * c.b};
    }

    /** Maps world points (px, y up) to image points (px, y down, origin at the top-left corner). */
    class ImageFrame
    {
    public:
        /** @param scale image px per world px, > 0 (checked by the callers). */
        ImageFrame(const WorldBounds &bounds, double scale) : bounds_(bounds), scale_(scale)
        {
        }

        double scale() const
        {
            return scale_;
        }

        /** The image point of world point `p`. */
        Vec2 toImage(const Vec2 &p) const
        {
            return {(p.x() - bounds_.xmin()) * scale_, (bounds_.ymax() - p.y()) * scale_};
        }

        /** The image displacement of world displacement `d` (y flipped). */
        Vec2 toImageOffset(const Vec2 &d) const
        {
            return {d.x() * scale_, -d.y() * scale_};
        }

    private:
        WorldBounds bounds_;
        double scale_;
    };

    /** One pair of a plan, with its colour and its motion. */
    struct PlannedPair
    {
        std::string name;
        Rgb colour;
        PairTrajectory trajectory;
    };

    /**
     * The pairs of `plan` (none if null), each coloured as the scenario pair of its name, or after the
     * scenario's pairs if it has no such pair.
     * @throws ModelError ("pairs[k].waypoints") if a pair's waypoints are empty, not finite or unordered.
     */
    std::vector<PlannedPair> plannedPairs(const Scenario &scenario, const Plan *plan);

    /** Whether `plan` (may be null) has a pair named `name`. */
    bool planHasPair(const Plan *plan, const std::string &name);

    /** The largest end time of `planned`, s, or kDefaultTrackDuration if that is not positive. */
    double displayDuration(const std::vector<PlannedPair> &planned);

    /** The corners of the stick rectangle of `pose`, `width` px wide (world px, counter-clockwise). */
    std::array<Vec2, 4> stickCorners(const PairPose &pose, double width);

    /** `value` printed with the printf `format` (one double conversion), for drawn text; messages use formatNumber(). */
    std::string printfNumber(const char *format, double value);

    using ImageFormat = twinmcs::ImageFormat;

    /**
     * The format of `path` by its ending, in any letter case.
     * @throws ompl::Exception naming `path` and its ending if that is neither ".png" nor ".svg", or if there is
     *         none.
     */
    ImageFormat imageFormatOf(const std::string &path);

    /**
     * round(worldLength * scale), the image side in px.
     * @throws ompl::Exception unless it is 1 to kMaxImageSide; `what` names the side in the message.
     */
    int imageSide(double worldLength, double scale, const char *what);
}  // namespace twinmcs::detail
