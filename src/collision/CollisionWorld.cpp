// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/CollisionWorld.h>

#include "StaticBroadphase.h"

#include <twinmcs/collision/ConvexDecomposition.h>
#include <twinmcs/collision/PlanarGeometry.h>
#include <twinmcs/model/ModelError.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace twinmcs
{
    namespace
    {
        // A pair at one pose, on the stack: its two disc centres, stick corners and axis-aligned box.
        struct PairShape
        {
            Vec2 discI;
            Vec2 discJ;
            std::array<Vec2, 4> stick;
            Vec2 lo;
            Vec2 hi;
        };

        PairShape shapeOf(const PairGeometry &geometry, const PairPose &pose)
        {
            PairShape s;
            s.discI = pose.robotI();
            s.discJ = pose.robotJ();
            s.stick = geometry.stickCorners(pose);
            const Vec2 r = Vec2::Constant(geometry.robotRadius());
            s.lo = (s.discI - r).cwiseMin(s.discJ - r);
            s.hi = (s.discI + r).cwiseMax(s.discJ + r);
            for (const Vec2 &c : s.stick)
            {
                s.lo = s.lo.cwiseMin(c);
                s.hi = s.hi.cwiseMax(c);
            }
            return s;
        }

        PairShape translated(const PairShape &s, const Vec2 &offset)
        {
            PairShape t = s;
            t.discI += offset;
            t.discJ += offset;
            for (Vec2 &c : t.stick)
            {
                c += offset;
            }
            t.lo += offset;
            t.hi += offset;
            return t;
        }

        // Euclidean distance between the boxes [alo, ahi] and [blo, bhi] (0 when they overlap): a lower bound
        // on the distance between anything inside them.
        double boxDistance(const Vec2 &alo, const Vec2 &ahi, const Vec2 &blo, const Vec2 &bhi)
        {
            const double gx = std::max(0.0, std::max(blo.x() - ahi.x(), alo.x() - bhi.x()));
            const double gy = std::max(0.0, std::max(blo.y() - ahi.y(), alo.y() - bhi.y()));
            return std::hypot(gx, gy);
        }

        // Exact distance between the pair s (discs of radius r) and the piece at its t = 0 place.
        double pieceDistance(const PairShape &s, double r, const ConvexPiece &piece)
        {
            if (piece.isCircle())
            {
                const double d = std::min(discDiscDistance(s.discI, r, piece.center(), piece.radius()),
                                          discDiscDistance(s.discJ, r, piece.center(), piece.radius()));
                if (d == 0.0)
                {
                    return 0.0;
                }
                return std::min(d, discConvexDistance(piece.center(), piece.radius(), s.stick.data(), s.stick.size()));
            }
            const Vec2 *v = piece.vertices().data();
            const std::size_t n = piece.vertices().size();
            const double d = std::min(discConvexDistance(s.discI, r, v, n), discConvexDistance(s.discJ, r, v, n));
            if (d == 0.0)
            {
                return 0.0;
            }
            return std::min(d, convexDistance(s.stick.data(), s.stick.size(), v, n));
        }

        // Exact distance between two pairs with discs of radius r.
        double shapeDistance(const PairShape &a, const PairShape &b, double r)
        {
            double d = std::min(discDiscDistance(a.discI, r, b.discI, r), discDiscDistance(a.discI, r, b.discJ, r));
            d = std::min(d, discDiscDistance(a.discJ, r, b.discI, r));
            d = std::min(d, discDiscDistance(a.discJ, r, b.discJ, r));
            const std::size_t n = a.stick.size();
            d = std::min(d, std::min(discConvexDistance(a.discI, r, b.stick.data(), n),
                                     discConvexDistance(a.discJ, r, b.stick.data(), n)));
            d = std::min(d, std::min(discConvexDistance(b.discI, r, a.stick.data(), n),
                                     discConvexDistance(b.discJ, r, a.stick.data(), n)));
            return std::min(d, convexDistance(a.stick.data(), n, b.stick.data(), n));
        }

        // The convex pieces of obstacle o.
        void addPieces(const Obstacle &obstacle, std::size_t o, std::vector<ConvexPiece> &out)
        {
            switch (obstacle.shape())
            {
                case Obstacle::Shape::Circle:
                    out.push_back(ConvexPiece::circle(obstacle.center(), obstacle.radius(), o, obstacle.motion()));
                    break;
                case Obstacle::Shape::Rectangle:
                {
                    std::vector<Vec2> corners = obstacle.outline();
                    if (signedArea(corners.data(), corners.size()) < 0.0)
                    {
                        std::reverse(corners.begin(), corners.end());
                    }
                    out.push_back(ConvexPiece::polygon(std::move(corners), o, obstacle.motion()));
                    break;
                }
                case Obstacle::Shape::Polygon:
                    for (std::vector<Vec2> &piece : decomposeSimplePolygon(obstacle.outline()))
                    {
                        out.push_back(ConvexPiece::polygon(std::move(piece), o, obstacle.motion()));
                    }
                    break;
            }
        }
    }  // namespace

    CollisionWorld::CollisionWorld(const WorldBounds &bounds, const std::vector<Obstacle> &obstacles,
                                   const PairGeometry &pair, std::vector<PairTrajectory> movingPairs)
      : bounds_(bounds), pair_(pair), obstacleCount_(obstacles.size()), movingPairs_(std::move(movingPairs))
    {
        for (const PairTrajectory &trajectory : movingPairs_)
            for (std::size_t k = 0; k < trajectory.segmentCount(); ++k)
            {
                const PairPose a = trajectory.poseAtWaypoint(k), b = trajectory.poseAtWaypoint(k + 1);
                const double travel = (b.center - a.center).norm() +
                                      pair_.reach(std::max(a.separation, b.separation)) *
                                          std::abs(PairTrajectory::headingDelta(a.heading, b.heading)) +
                                      0.5 * std::abs(b.separation - a.separation);
                const double duration = trajectory.waypoints()[k + 1][0] - trajectory.waypoints()[k][0];
                maxObstacleSpeed_ = std::max(maxObstacleSpeed_, travel / duration);
            }
        std::vector<ConvexPiece> moving;
        for (std::size_t o = 0; o < obstacles.size(); ++o)
        {
            try
            {
                addPieces(obstacles[o], o, obstacles[o].motion().isStatic() ? pieces_ : moving);
                maxObstacleSpeed_ = std::max(maxObstacleSpeed_, obstacles[o].motion().maxSpeed());
            }
            catch (const ModelError &e)
            {
                const std::string field = e.field().empty() ? "" : "." + e.field();
                throw ModelError("obstacles[" + std::to_string(o) + "]" + field, e.reason());
            }
        }
        staticPieceCount_ = pieces_.size();
        pieces_.insert(pieces_.end(), moving.begin(), moving.end());
        broadphase_ = std::make_unique<StaticBroadphase>(pieces_, staticPieceCount_);
    }

    CollisionWorld::~CollisionWorld() = default;

    double CollisionWorld::staticObstacleClearance(const PairPose &pose, double cap) const
    {
        if (!(cap > 0.0))
        {
            return 0.0;
        }
        const PairShape shape = shapeOf(pair_, pose);
        const double r = pair_.robotRadius();
        // best only shrinks; the walk rereads it, so subtrees farther than the nearest piece found are skipped.
        double best = cap;
        broadphase_->forEachNear(shape.lo, shape.hi, best, [&](std::size_t k) {
            const ConvexPiece &piece = pieces_[k];
            if (boxDistance(shape.lo, shape.hi, piece.aabbMin(), piece.aabbMax()) < best)
            {
                best = std::min(best, pieceDistance(shape, r, piece));
            }
            return best > 0.0;
        });
        return best;
    }

    double CollisionWorld::obstacleClearance(const PairPose &pose, double t, double cap) const
    {
        double best = staticObstacleClearance(pose, cap);
        for (std::size_t k = 0; k < movingPairs_.size() && best > 0.0; ++k)
        {
            best = std::min(best, pairClearance(pose, movingPairs_[k].poseAt(t), best));
        }
        if (staticPieceCount_ == pieces_.size() || !(best > 0.0))
        {
            return best;
        }
        const PairShape shape = shapeOf(pair_, pose);
        const double r = pair_.robotRadius();
        for (std::size_t k = staticPieceCount_; k < pieces_.size() && best > 0.0; ++k)
        {
            const ConvexPiece &piece = pieces_[k];
            // Move the pair back by the piece's displacement instead of moving the piece: same distance.
            const Vec2 back = -piece.motion().displacementAt(t);
            const Vec2 lo = shape.lo + back;
            const Vec2 hi = shape.hi + back;
            if (boxDistance(lo, hi, piece.aabbMin(), piece.aabbMax()) < best)
            {
                best = std::min(best, pieceDistance(translated(shape, back), r, piece));
            }
        }
        return best;
    }

    void CollisionWorld::visitObstaclesWithin(const PairPose &pose, double t, double radius,
                                              ObstacleCallback callback, void *context) const
    {
        if (!(radius > 0.0))
        {
            return;
        }
        const PairShape shape = shapeOf(pair_, pose);
        const double r = pair_.robotRadius();
        // The pieces of one obstacle are contiguous in pieces_ (static and moving ones apart), so the obstacle
        // of piece k is reported by its lowest-index piece within the radius, with the minimum over its pieces.
        const auto distanceTo = [&](std::size_t k) {
            const ConvexPiece &piece = pieces_[k];
            if (k < staticPieceCount_)
            {
                if (boxDistance(shape.lo, shape.hi, piece.aabbMin(), piece.aabbMax()) >= radius)
                {
                    return radius;
                }
                return pieceDistance(shape, r, piece);
            }
            const Vec2 back = -piece.motion().displacementAt(t);
            if (boxDistance(shape.lo + back, shape.hi + back, piece.aabbMin(), piece.aabbMax()) >= radius)
            {
                return radius;
            }
            return pieceDistance(translated(shape, back), r, piece);
        };
        const auto report = [&](std::size_t k) {
            const double dk = distanceTo(k);
            if (dk >= radius)
            {
                return;
            }
            const std::size_t o = pieces_[k].obstacle();
            const std::size_t groupBegin = k < staticPieceCount_ ? 0 : staticPieceCount_;
            const std::size_t groupEnd = k < staticPieceCount_ ? staticPieceCount_ : pieces_.size();
            for (std::size_t m = k; m > groupBegin && pieces_[m - 1].obstacle() == o; --m)
            {
                if (distanceTo(m - 1) < radius)
                {
                    return;
                }
            }
            double best = dk;
            for (std::size_t m = k + 1; m < groupEnd && pieces_[m].obstacle() == o; ++m)
            {
                best = std::min(best, distanceTo(m));
            }
            callback(context, o, best);
        };
        broadphase_->forEachNear(shape.lo, shape.hi, radius, [&](std::size_t k) {
            report(k);
            return true;
        });
        for (std::size_t k = staticPieceCount_; k < pieces_.size(); ++k)
        {
            report(k);
        }
    }

    double CollisionWorld::boundsClearance(const PairPose &pose) const
    {
        const Vec2 lo(bounds_.xmin(), bounds_.ymin());
        const Vec2 hi(bounds_.xmax(), bounds_.ymax());
        const double r = pair_.robotRadius();
        const auto wallGap = [&](const Vec2 &p, double inflate) {
            const Vec2 low = p - lo;
            const Vec2 high = hi - p;
            return std::min(low.minCoeff(), high.minCoeff()) - inflate;
        };
        double d = std::min(wallGap(pose.robotI(), r), wallGap(pose.robotJ(), r));
        for (const Vec2 &c : pair_.stickCorners(pose))
        {
            d = std::min(d, wallGap(c, 0.0));
        }
        return std::max(0.0, d);
    }

    double CollisionWorld::pairClearance(const PairPose &a, const PairPose &b, double cap) const
    {
        // Each pair lies in the disc of radius reach() around its stick centre: pairs whose discs are at
        // least `cap` apart need no exact distance.
        const double apart =
            (a.center - b.center).norm() - pair_.reach(a.separation) - pair_.reach(b.separation);
        if (apart >= cap)
            return cap;
        return std::min(cap, shapeDistance(shapeOf(pair_, a), shapeOf(pair_, b), pair_.robotRadius()));
    }

    double CollisionWorld::movingPairsClearFrom(const PairPose &pose, double clearance) const
    {
        double from = 0.0;
        for (const PairTrajectory &trajectory : movingPairs_)
        {
            const double cap = 2.0 * clearance + 1.0;
            if (pairClearance(pose, trajectory.poseAt(trajectory.endTime()), cap) <= clearance)
            {
                return std::numeric_limits<double>::infinity();
            }
            // The latest time in [a, b] at which the moving pair may be within `clearance` (or `from` if none):
            // the clearance at a minus how far the pair's points can move by b is a lower bound over [a, b].
            const auto latestClose = [&](auto &&self, double a, double b, double speed) -> double {
                if (b <= from)
                {
                    return from;
                }
                const double c = pairClearance(pose, trajectory.poseAt(a), cap + speed * (b - a));
                if (c - speed * (b - a) > clearance)
                {
                    return from;
                }
                if (b - a < 1e-6)
                {
                    return b;
                }
                const double middle = 0.5 * (a + b);
                const double later = self(self, middle, b, speed);
                return later > from ? later : self(self, a, middle, speed);
            };
            for (std::size_t k = trajectory.segmentCount(); k-- > 0;)
            {
                const Waypoint &a = trajectory.waypoints()[k], &b = trajectory.waypoints()[k + 1];
                if (b[0] <= from)
                {
                    break;
                }
                const PairPose pa = PairTrajectory::poseOf(a), pb = PairTrajectory::poseOf(b);
                const double travel = (pb.center - pa.center).norm() +
                                      pair_.reach(std::max(pa.separation, pb.separation)) *
                                          std::abs(PairTrajectory::headingDelta(pa.heading, pb.heading)) +
                                      0.5 * std::abs(pb.separation - pa.separation);
                const double latest = latestClose(latestClose, a[0], b[0], travel / (b[0] - a[0]));
                if (latest > from)
                {
                    from = latest;
                    break;
                }
            }
        }
        return from;
    }

    double CollisionWorld::clearance(const PairPose &pose, double t, double cap) const
    {
        const double walls = boundsClearance(pose);
        return obstacleClearance(pose, t, std::min(cap, walls));
    }
}  // namespace twinmcs
