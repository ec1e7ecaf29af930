// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/ConvexPiece.h>
#include <twinmcs/collision/PairGeometry.h>
#include <twinmcs/model/PairPose.h>
#include <twinmcs/model/Obstacle.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/WorldBounds.h>

#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace twinmcs
{
    class StaticBroadphase;

    /**
     * The obstacles of a scenario as exact planar convex pieces (circles and convex polygons; non-convex
     * polygons are decomposed), with a broadphase (FCL's dynamic AABB tree) over the static pieces so that a
     * query costs about log(obstacles), and the world bounds.
     *
     * Every query is const, thread-safe, and allocation-free. Distances are exact (up to floating point):
     * they are computed by our own planar code, never by FCL's distance(), which over-reports on boxes and
     * convex prisms. A clearance of 0 means touching or overlapping; touching counts as a collision.
     */
    class CollisionWorld
    {
    public:
        /**
         * @param bounds the world's rectangle; leaving it is a collision.
         * @param obstacles the scenario's obstacles, static and moving.
         * @param pair the geometry of the pairs whose clearance is asked.
         * @param movingPairs other pairs of this world's geometry that move along timed trajectories (before
         *        its first waypoint a pair is at its first, after its last at its last, for ever): obstacles
         *        for obstacleClearance() and clearance() at their pose at the query's time (prioritised
         *        planning: the pairs planned before). A trajectory of one waypoint is a pair parked for ever.
         * @throws ModelError if an obstacle cannot be decomposed into convex pieces.
         */
        CollisionWorld(const WorldBounds &bounds, const std::vector<Obstacle> &obstacles, const PairGeometry &pair,
                       std::vector<PairTrajectory> movingPairs = {});
        ~CollisionWorld();
        CollisionWorld(const CollisionWorld &) = delete;
        CollisionWorld &operator=(const CollisionWorld &) = delete;

        /** The world's bounds. */
        const WorldBounds &bounds() const { return bounds_; }
        /** The shape of every robot pair. */
        const PairGeometry &pairGeometry() const { return pair_; }
        /** All convex pieces at t = 0, static ones first. */
        const std::vector<ConvexPiece> &pieces() const { return pieces_; }
        /** Number of scenario obstacles. */
        std::size_t obstacleCount() const { return obstacleCount_; }
        /** The other pairs moving along trajectories (constructor), in the order given. */
        const std::vector<PairTrajectory> &movingPairs() const { return movingPairs_; }
        /** True if some obstacle moves or some moving pair is given: states then need time. */
        bool hasMovingObstacles() const { return maxObstacleSpeed_ > 0.0 || !movingPairs_.empty(); }
        /**
         * An upper bound on the speed of every obstacle's points and of every point of a moving pair (px/s; a
         * pair's segment moves its points at most |dc| + reach |dheading| + |ds| / 2 over its duration); 0 in
         * a static world.
         */
        double maxObstacleSpeed() const { return maxObstacleSpeed_; }

        /**
         * Exact distance (px) between the pair at `pose` (two discs and the stick) and the nearest obstacle or
         * moving pair at time t (s), or `cap` if every one is at least `cap` away. 0 when touching or overlapping.
         */
        double obstacleClearance(const PairPose &pose, double t = 0.0, double cap = kNoCap) const;

        /**
         * As obstacleClearance(), against the static obstacles only (those that never move): what a pose
         * parked for ever must keep clear of whatever the time.
         */
        double staticObstacleClearance(const PairPose &pose, double cap = kNoCap) const;

        /**
         * Exact distance (px) from the pair at `pose` to the world's boundary: positive when the whole pair is
         * strictly inside, 0 when it touches or crosses the boundary.
         */
        double boundsClearance(const PairPose &pose) const;

        /**
         * Exact distance (px) between two pairs of this world's geometry, or `cap` if they are at least `cap`
         * apart; 0 when touching or overlapping.
         */
        double pairClearance(const PairPose &a, const PairPose &b, double cap = kNoCap) const;

        /** min(obstacleClearance, boundsClearance): the pair's clearance from everything static or moving. */
        double clearance(const PairPose &pose, double t = 0.0, double cap = kNoCap) const;

        /**
         * Calls visit(obstacle, clearance) once for every scenario obstacle (moving pairs are not visited) whose exact distance (px) from the
         * pair at `pose` at time t (s) is below `radius` (px), with that distance (0 when touching or
         * overlapping); a non-convex obstacle is reported once, with the minimum over its convex pieces.
         * Uses the broadphase; allocation-free. The order of the visits is unspecified.
         */
        template <typename Visitor>
        void forEachObstacleWithin(const PairPose &pose, double t, double radius, Visitor &&visit) const
        {
            using V = std::remove_reference_t<Visitor>;
            visitObstaclesWithin(
                pose, t, radius,
                [](void *context, std::size_t obstacle, double clearance) {
                    (*static_cast<V *>(context))(obstacle, clearance);
                },
                const_cast<void *>(static_cast<const void *>(&visit)));
        }

        /**
         * The earliest time (s) from which every moving pair stays more than `clearance` (px) away from the pair
         * parked at `pose` for ever: 0 if none ever comes that close, +infinity if one is parked that close at
         * the end of its trajectory. Conservative: segments are split (by the displacement bound of the moving
         * pair) until they are shown clear or are shorter than 1e-6 s, and an unresolved piece counts as close
         * up to its end.
         */
        double movingPairsClearFrom(const PairPose &pose, double clearance) const;

        /** A cap meaning "no cap". */
        static constexpr double kNoCap = 1e300;

    private:
        using ObstacleCallback = void (*)(void *context, std::size_t obstacle, double clearance);
        void visitObstaclesWithin(const PairPose &pose, double t, double radius, ObstacleCallback callback,
                                  void *context) const;

        WorldBounds bounds_;
        PairGeometry pair_;
        std::vector<ConvexPiece> pieces_;
        std::size_t staticPieceCount_{0};
        std::size_t obstacleCount_{0};
        double maxObstacleSpeed_{0.0};
        std::vector<PairTrajectory> movingPairs_;
        std::unique_ptr<StaticBroadphase> broadphase_;
    };
}  // namespace twinmcs
