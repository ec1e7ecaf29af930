// SPDX-License-Identifier: BSD-3-Clause
#include "SceneDrawing.h"

#include <twinmcs/model/ObstacleMotion.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace twinmcs::detail
{
    namespace
    {
        // Largest step when sampling a segment of a plan: heading (rad) and robot travel (world px).
        constexpr double kMaxHeadingStep = 3.0 * kPi / 180.0;
        constexpr double kMaxTravelStep = 2.0;
        constexpr int kMaxSamplesPerSegment = 256;

        // The point a track follows: the centre of a circle or rectangle, a polygon's area centroid (t = 0).
        Vec2 visualCentre(const Obstacle &obstacle)
        {
            const std::vector<Vec2> &points = obstacle.outline();
            if (obstacle.shape() != Obstacle::Shape::Polygon || points.size() < 3)
                return obstacle.center();
            double area = 0.0;
            Vec2 sum = Vec2::Zero();
            const Vec2 &origin = points.front();
            for (std::size_t k = 0; k < points.size(); ++k)
            {
                const Vec2 a = points[k] - origin;
                const Vec2 b = points[(k + 1) % points.size()] - origin;
                const double cross = a.x() * b.y() - a.y() * b.x();
                area += cross;
                sum += cross * (a + b);
            }
            if (std::abs(area) < 1e-12)
                return obstacle.center();
            return origin + sum / (3.0 * area);
        }
    }  // namespace

    SceneDrawing::SceneDrawing(const Canvas &canvas, const Scenario &scenario) : canvas_(canvas), scenario_(scenario)
    {
    }

    void SceneDrawing::obstaclePath(const Obstacle &obstacle, const Vec2 &displacement) const
    {
        if (obstacle.shape() == Obstacle::Shape::Circle)
        {
            canvas_.circlePath(obstacle.center() + displacement, obstacle.radius());
            return;
        }
        std::vector<Vec2> points;
        points.reserve(obstacle.outline().size());
        for (const Vec2 &p : obstacle.outline())
            points.push_back(p + displacement);
        canvas_.polygonPath(points);
    }

    void SceneDrawing::drawArrowHead(const Vec2 &from, const Vec2 &to) const
    {
        const Vec2 a = canvas_.toImage(from);
        const Vec2 b = canvas_.toImage(to);
        const Vec2 d = b - a;
        if (d.norm() < 1e-9 || !b.allFinite() || b.cwiseAbs().maxCoeff() > Canvas::kSafeCoordinate)
            return;
        const Vec2 u = d / d.norm();
        const Vec2 n(-u.y(), u.x());
        const Vec2 base = b - kArrowLength * u;
        cairo_t *cr = canvas_.cr();
        cairo_move_to(cr, b.x(), b.y());
        cairo_line_to(cr, base.x() + 0.4 * kArrowLength * n.x(), base.y() + 0.4 * kArrowLength * n.y());
        cairo_line_to(cr, base.x() - 0.4 * kArrowLength * n.x(), base.y() - 0.4 * kArrowLength * n.y());
        cairo_close_path(cr);
        canvas_.fill(kTrack, 1.0);
    }

    // A moving obstacle's track (dashed), with an arrow and an outline ghost where it ends.
    void SceneDrawing::drawTrack(const Obstacle &obstacle, double duration) const
    {
        const ObstacleMotion &motion = obstacle.motion();
        const Vec2 centre = visualCentre(obstacle);
        std::vector<Vec2> track;
        Vec2 endDisplacement = Vec2::Zero();
        if (motion.type() == ObstacleMotion::Type::Linear)
        {
            endDisplacement = motion.velocity() * duration;
            track = {centre, centre + endDisplacement};
        }
        else if (motion.type() == ObstacleMotion::Type::Waypoints)
        {
            const Vec2 &first = motion.points().front();
            for (const Vec2 &p : motion.points())
                track.push_back(centre + (p - first));
            endDisplacement = motion.points().back() - first;
        }
        if (track.size() < 2)
            return;
        canvas_.polylinePath(track);
        canvas_.dashedStroke(kTrack, 1.0, kTrackWidth);
        const bool loop =
            motion.type() == ObstacleMotion::Type::Waypoints && motion.cycle() == ObstacleMotion::Cycle::Loop;
        if (loop)
        {
            // The track ends where it starts, under the obstacle: arrows along the way instead.
            for (std::size_t k = 1; k < track.size(); ++k)
                drawArrowHead(track[k - 1], 0.5 * (track[k - 1] + track[k]));
        }
        else
            drawArrowHead(track[track.size() - 2], track.back());
        if (endDisplacement.norm() * canvas_.scale() > 1.0)
        {
            obstaclePath(obstacle, endDisplacement);
            canvas_.dashedStroke(kTrack, 1.0, kTrackWidth);
        }
    }

    void SceneDrawing::stickPath(const PairPose &pose) const
    {
        const std::array<Vec2, 4> corners = stickCorners(pose, scenario_.stick().width());
        canvas_.polygonPath({corners.begin(), corners.end()});
    }

    // The stick's two long sides outside the robot discs (the whole outline if the stick is wider).
    void SceneDrawing::ghostStickSides(const PairPose &pose) const
    {
        const double radius = scenario_.robot().radius();
        const double halfWidth = 0.5 * scenario_.stick().width();
        if (halfWidth >= radius)
        {
            stickPath(pose);
            return;
        }
        const double trim = std::sqrt(radius * radius - halfWidth * halfWidth);
        const double halfLength = 0.5 * pose.separation - trim;
        if (halfLength <= 0.0)
            return;
        const Vec2 a = halfLength * pose.axis();
        const Vec2 n = halfWidth * Vec2(-pose.axis().y(), pose.axis().x());
        canvas_.polylinePath({pose.center - a - n, pose.center + a - n});
        canvas_.polylinePath({pose.center - a + n, pose.center + a + n});
    }

    void SceneDrawing::drawPose(const PairPose &pose, const Rgb &colour, PoseStyle style) const
    {
        const double radius = scenario_.robot().radius();
        const auto robots = [&] {
            canvas_.circlePath(pose.robotI(), radius);
            canvas_.circlePath(pose.robotJ(), radius);
        };
        cairo_t *cr = canvas_.cr();
        switch (style)
        {
            case PoseStyle::Start:
                // Hollow: outlines over white, the stick's ends hidden under the robots.
                stickPath(pose);
                canvas_.fillKeepingPath(kBackground, 0.6);
                canvas_.stroke(colour, 1.0, kMarkerWidth);
                robots();
                canvas_.fillKeepingPath(kBackground, 1.0);
                canvas_.stroke(colour, 1.0, kMarkerWidth);
                break;
            case PoseStyle::Goal:
                // Filled: the union of stick and robots in one translucent tone.
                cairo_push_group(cr);
                stickPath(pose);
                canvas_.fill(colour, 1.0);
                robots();
                canvas_.fill(colour, 1.0);
                cairo_pop_group_to_source(cr);
                cairo_paint_with_alpha(cr, 0.45);
                break;
            case PoseStyle::Ghost:
                // The outline of the union, faint: the stick's sides end where they enter the robots.
                ghostStickSides(pose);
                robots();
                canvas_.stroke(colour, 0.45, kGhostWidth);
                break;
            case PoseStyle::Current:
                stickPath(pose);
                canvas_.fillKeepingPath(colour, kPoseStickAlpha);
                canvas_.stroke(darker(colour), 1.0, kPoseOutlineWidth);
                robots();
                canvas_.fillKeepingPath(colour, 1.0);
                canvas_.stroke(darker(colour), 1.0, kPoseOutlineWidth);
                // A light dot marks robot i, so that the stick's heading can be read.
                canvas_.circlePath(pose.robotI(), kRobotDotFraction * radius);
                canvas_.fill(kBackground, kRobotDotAlpha);
                break;
        }
    }

    // The robots' traces along the interpolation, sampled finely enough that turns show as curves.
    void SceneDrawing::drawTraces(const PairTrajectory &trajectory, const Rgb &colour) const
    {
        std::vector<Vec2> traceI{trajectory.poseAtWaypoint(0).robotI()};
        std::vector<Vec2> traceJ{trajectory.poseAtWaypoint(0).robotJ()};
        std::vector<Vec2> centres{trajectory.poseAtWaypoint(0).center};
        for (std::size_t k = 0; k < trajectory.segmentCount(); ++k)
        {
            const PairPose from = trajectory.poseAtWaypoint(k);
            const PairPose to = trajectory.poseAtWaypoint(k + 1);
            const double turn = std::abs(PairTrajectory::headingDelta(from.heading, to.heading));
            const double travel = (to.center - from.center).norm() +
                                  0.5 * std::max(from.separation, to.separation) * turn +
                                  std::abs(to.separation - from.separation);
            const double steps = std::ceil(std::max(turn / kMaxHeadingStep, travel / kMaxTravelStep));
            const int n = static_cast<int>(std::clamp(steps, 1.0, double(kMaxSamplesPerSegment)));
            for (int s = 1; s <= n; ++s)
            {
                const PairPose pose = PairTrajectory::interpolate(from, to, double(s) / n);
                traceI.push_back(pose.robotI());
                traceJ.push_back(pose.robotJ());
            }
            centres.push_back(to.center);
        }
        canvas_.polylinePath(traceI);
        canvas_.polylinePath(traceJ);
        canvas_.stroke(colour, 0.55, kTraceWidth);
        canvas_.polylinePath(centres);
        canvas_.stroke(colour, 1.0, kPathWidth);
    }
}  // namespace twinmcs::detail
