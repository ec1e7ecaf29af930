// SPDX-License-Identifier: BSD-3-Clause
#include "Picture.h"

#include "Canvas.h"
#include "Legend.h"
#include "SceneDrawing.h"

#include <twinmcs/model/ObstacleMotion.h>
#include <twinmcs/model/PairTrajectory.h>

#include <ompl/util/Exception.h>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace twinmcs::detail
{
    namespace
    {
        using PoseStyle = SceneDrawing::PoseStyle;

        // Instants drawn between a pair's start and end.
        constexpr int kGhostCount = 4;

        struct CairoDeleter
        {
            void operator()(cairo_t *cr) const
            {
                cairo_destroy(cr);
            }
            void operator()(cairo_surface_t *surface) const
            {
                cairo_surface_destroy(surface);
            }
        };
        using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
        using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

        cairo_status_t appendBytes(void *closure, const unsigned char *data, unsigned int length)
        {
            static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
            return CAIRO_STATUS_SUCCESS;
        }

        // The white background, the tracks of the moving obstacles (over `duration` s) and the obstacles at
        // options.time: all of them, or with `staticOnly` the static ones.
        void drawGround(const Canvas &canvas, const SceneDrawing &scene, const Scenario &scenario,
                        const RenderOptions &options, double duration, bool staticOnly)
        {
            cairo_t *cr = canvas.cr();
            cairo_set_source_rgb(cr, kBackground.r, kBackground.g, kBackground.b);
            cairo_paint(cr);
            const double obstacleTime = std::max(options.time, 0.0);
            for (const Obstacle &obstacle : scenario.obstacles())
                if (!obstacle.motion().isStatic())
                    scene.drawTrack(obstacle, duration);
            for (const Obstacle &obstacle : scenario.obstacles())
                if (!staticOnly || obstacle.motion().isStatic())
                    scene.obstaclePath(obstacle, obstacle.motion().displacementAt(obstacleTime));
            canvas.fill(kObstacle, 1.0);
        }

        void drawFrame(const Canvas &canvas)
        {
            cairo_rectangle(canvas.cr(), 0.5 * kFrameWidth, 0.5 * kFrameWidth, canvas.width() - kFrameWidth,
                            canvas.height() - kFrameWidth);
            canvas.stroke(kFrame, 1.0, kFrameWidth);
        }

        // Every scenario pair's goal and start markers, then the traces and paths of the plan's pairs.
        void drawMarkersAndPaths(const SceneDrawing &scene, const Scenario &scenario,
                                 const std::vector<PlannedPair> &planned)
        {
            for (std::size_t k = 0; k < scenario.pairs().size(); ++k)
            {
                const PairSpec &spec = scenario.pairs()[k];
                scene.drawPose(PairPose::fromPlacement(spec.goal()), pairColour(k), PoseStyle::Goal);
                scene.drawPose(PairPose::fromPlacement(spec.start()), pairColour(k), PoseStyle::Start);
            }
            for (const PlannedPair &pair : planned)
                scene.drawTraces(pair.trajectory, pair.colour);
        }

        // The scenario pairs that `plan` (may be null) does not have, where they stay: at their start.
        void drawUnplannedPairs(const SceneDrawing &scene, const Scenario &scenario, const Plan *plan)
        {
            for (std::size_t k = 0; k < scenario.pairs().size(); ++k)
            {
                const PairSpec &spec = scenario.pairs()[k];
                if (!planHasPair(plan, spec.name()))
                    scene.drawPose(PairPose::fromPlacement(spec.start()), pairColour(k), PoseStyle::Current);
            }
        }

        // The plan's pairs at time t, s.
        void drawPlannedPairsAt(const SceneDrawing &scene, const std::vector<PlannedPair> &planned, double t)
        {
            for (const PlannedPair &pair : planned)
                scene.drawPose(pair.trajectory.poseAt(t), pair.colour, PoseStyle::Current);
        }

        // The plan's pairs as a time-lapse: kGhostCount ghosts between start and end, then each at its end.
        void drawPlannedPairsOverTime(const SceneDrawing &scene, const std::vector<PlannedPair> &planned)
        {
            for (const PlannedPair &pair : planned)
            {
                const double start = pair.trajectory.startTime();
                const double span = pair.trajectory.endTime() - start;
                for (int g = 1; g <= kGhostCount && span > 0.0; ++g)
                    scene.drawPose(pair.trajectory.poseAt(start + span * g / (kGhostCount + 1)), pair.colour,
                                   PoseStyle::Ghost);
            }
            for (const PlannedPair &pair : planned)
                scene.drawPose(pair.trajectory.poseAt(pair.trajectory.endTime()), pair.colour, PoseStyle::Current);
        }

        // The static drawing, one layer of it; returns the legend's clock slot, if it has one.
        std::optional<ClockSlot> draw(const Canvas &canvas, const Scenario &scenario, const Plan *plan,
                                      const RenderOptions &options, PictureLayer layer)
        {
            const std::vector<PlannedPair> planned = plannedPairs(scenario, plan);
            cairo_t *cr = canvas.cr();
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
            const double duration = std::max(displayDuration(planned), options.time);
            if (layer == PictureLayer::LegendWithClock)
            {
                const std::string widest = "t = " + printfNumber("%.2f", duration) + " s";
                return Legend(scenario, plan, planned, options, widest).draw(canvas);
            }
            const SceneDrawing scene(canvas, scenario);
            if (layer != PictureLayer::Marks)
            {
                drawGround(canvas, scene, scenario, options, duration, layer == PictureLayer::Ground);
                if (layer == PictureLayer::Ground)
                    return std::nullopt;
            }
            drawFrame(canvas);
            drawMarkersAndPaths(scene, scenario, planned);
            if (layer == PictureLayer::Marks)
            {
                // The planned pairs move in an animation: only the others are still.
                drawUnplannedPairs(scene, scenario, plan);
                return std::nullopt;
            }
            if (options.time >= 0.0)
            {
                drawUnplannedPairs(scene, scenario, plan);
                drawPlannedPairsAt(scene, planned, options.time);
            }
            else
                drawPlannedPairsOverTime(scene, planned);
            return Legend(scenario, plan, planned, options, "").draw(canvas);
        }

        void checkStatus(cairo_status_t status, const std::string &what)
        {
            if (status != CAIRO_STATUS_SUCCESS)
                throw ompl::Exception(what + ": cannot draw: " + cairo_status_to_string(status));
        }
    }  // namespace

    Picture drawPicture(const Scenario &scenario, const Plan *plan, const RenderOptions &options, int width,
                        int height, ImageFormat format, PictureLayer layer, const std::string &what)
    {
        const ImageFrame frame(scenario.bounds(), options.scale);
        Picture picture;
        if (format == ImageFormat::Png)
        {
            SurfacePtr surface(cairo_image_surface_create(
                layer == PictureLayer::Whole || layer == PictureLayer::Ground ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32,
                width, height));
            checkStatus(cairo_surface_status(surface.get()), what);
            {
                CairoPtr cr(cairo_create(surface.get()));
                picture.clock = draw(Canvas(cr.get(), frame, width, height), scenario, plan, options, layer);
                checkStatus(cairo_status(cr.get()), what);
            }
            checkStatus(cairo_surface_write_to_png_stream(surface.get(), appendBytes, &picture.bytes), what);
        }
        else
        {
            SurfacePtr surface(cairo_svg_surface_create_for_stream(appendBytes, &picture.bytes, width, height));
            checkStatus(cairo_surface_status(surface.get()), what);
            cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
            {
                CairoPtr cr(cairo_create(surface.get()));
                picture.clock = draw(Canvas(cr.get(), frame, width, height), scenario, plan, options, layer);
                checkStatus(cairo_status(cr.get()), what);
            }
            cairo_surface_finish(surface.get());
            checkStatus(cairo_surface_status(surface.get()), what);
        }
        return picture;
    }
}  // namespace twinmcs::detail
