// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/model/PairPose.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace twinmcs
{
    /**
     * How a PairGuide lays its lattice. A value type: the constructor validates.
     */
    class PairGuideOptions
    {
    public:
        /**
         * @param resolution the lattice's spacing in x and y, px; 0 chooses it: the finest spacing, not below
         *        kMinResolution, whose lattice has at most maxCells cells.
         * @param headings heading bins over the full turn, a multiple of 4.
         * @param maxCells the most cells (x, y and heading) the lattice may have, >= 1000; bounds the memory
         *        (8 bytes a cell) and the build time.
         * @param safetyMargin the clearance (px) at or below which a pose is invalid, as the validity checker's.
         * @throws ModelError naming the option and the value when one is out of range.
         */
        PairGuideOptions(double resolution = 0.0, unsigned int headings = 16, std::size_t maxCells = 1u << 18,
                         double safetyMargin = 1e-3);

        /** The lattice spacing as given, px (0: chosen by the guide). */
        double resolution() const { return resolution_; }
        /** Heading bins over the full turn. */
        unsigned int headings() const { return headings_; }
        /** The most cells of the lattice. */
        std::size_t maxCells() const { return maxCells_; }
        /** The clearance (px) at or below which a pose is invalid. */
        double safetyMargin() const { return safetyMargin_; }

        /** True if every option is equal (the same lattice). */
        bool operator==(const PairGuideOptions &o) const
        {
            return resolution_ == o.resolution_ && headings_ == o.headings_ && maxCells_ == o.maxCells_ &&
                   safetyMargin_ == o.safetyMargin_;
        }

        /** The finest automatic spacing, px. */
        static constexpr double kMinResolution = 2.5;

    private:
        double resolution_;
        unsigned int headings_;
        std::size_t maxCells_;
        double safetyMargin_;
    };

    /**
     * A navigation function for one robot pair and one goal pose: the cost-to-go over the pair's poses
     * (stick centre x, y and heading; the separation is the goal's), with the goal as its only minimum.
     *
     * It is Dijkstra's algorithm from the goal over a lattice of poses (Barraquand, Langlois & Latombe,
     * "Numerical potential field techniques for robot path planning", 1992, on a configuration-space grid with
     * orientation; the wavefront expansion as in Barraquand & Latombe's Randomized Path Planner, 1991). A
     * lattice pose is valid when its exact clearance from the static obstacles and the bounds exceeds the
     * safety margin; an edge between neighbours
     * (10 per cell: the 8 neighbours in x and y at the same heading, and one heading bin either way in
     * place) is used only when the clearances c_a and c_b of its ends satisfy c_a + c_b > D + 2 margin, where D bounds how far
     * any point of the pair moves along the edge (|dc| + reach |dheading|, the StickPairStateSpace distance):
     * then no point comes closer than (c_a + c_b - D) / 2 > margin at any instant, so every lattice edge is a
     * certified motion, exactly as the CertifiedMotionValidator would certify it. The goal is joined to the
     * lattice cells around it by the same test.
     *
     * The cost of an edge is how far the robots travel: |dc| + (separation / 2) |dheading|, px. Moving
     * obstacles are ignored (the guide plans with the static ones; the local search handles the others).
     *
     * Clearances are computed lazily, once per cell reached; memory is 8 bytes a cell plus the queue. Every
     * query is const, thread-safe and allocation-free.
     */
    class PairGuide
    {
    public:
        /**
         * Builds the cost-to-go (fast marching over every cell reachable from the goal).
         * @param world the obstacles and bounds (only referenced during construction).
         * @param goal the goal pose; its separation is every lattice pose's.
         * @param options the lattice.
         * @param stop polled every few thousand cells while building, if given: when it returns true the build
         *        stops and the guide is incomplete (complete() is false; its values are only upper bounds of the
         *        near part).
         */
        PairGuide(const CollisionWorld &world, const PairPose &goal, const PairGuideOptions &options,
                  const std::function<bool()> &stop = {});

        /** False when the build was stopped before it reached every cell it could. */
        bool complete() const { return complete_; }

        /**
         * The cost-to-go of a pose, px: over the lattice cells around it (the 2 x 2 x 2 that enclose it, or the
         * 4 x 4 x 4 when none of those is reached), the least of the cell's cost-to-go plus the travel from the
         * pose to the cell. Infinity when no cell near it is reached from the goal.
         */
        double costToGo(const PairPose &pose) const;

        /**
         * The guide's path from `from`: up to `capacity` poses, starting at the lattice cell near `from` that
         * has the least cost-to-go plus travel, each next one the neighbour along which the cost-to-go falls
         * most, the goal last when it is reached within `capacity`. Consecutive poses are certified lattice
         * edges; the move from `from` to the first pose is not checked here.
         * @return the number of poses written (0 when costToGo(from) is infinite).
         */
        std::size_t descent(const PairPose &from, PairPose *out, std::size_t capacity) const;

        /**
         * Dijkstra by travel over the lattice (Dijkstra 1959) from the cell near `from` to the nearest cell whose
         * pose satisfies `target`, through cells reached from the goal (so the goal stays reachable from where
         * it ends) along certified edges that also keep clear of bodies the guide does not know (other pairs):
         * `clearanceFrom(pose)` is a pose's exact clearance from them, px, and an edge is used only when those of
         * its ends sum to more than its sweep plus twice the margin, the certification of the lattice's edges.
         * At most `maxCells` cells are settled. This is where a pair can make way for another (StepRecovery).
         * @return the path's poses, from the cell near `from` to the target cell; empty when none is found
         *         (the move from `from` to the first pose is not checked here).
         */
        std::vector<PairPose> nearestWhere(const PairPose &from, const std::function<double(const PairPose &)> &clearanceFrom,
                                           const std::function<bool(const PairPose &)> &target,
                                           std::size_t maxCells) const;

        /** The goal pose. */
        const PairPose &goal() const { return goal_; }
        /** The lattice spacing in x and y, px. */
        double resolution() const { return h_; }
        /** Heading bins over the full turn. */
        unsigned int headings() const { return headings_; }
        /** Lattice cells (x, y, heading). */
        std::size_t cellCount() const { return nodes_.size(); }
        /** Cells reached from the goal. */
        std::size_t reachedCount() const { return reached_; }
        /** Wall-clock time of the construction, s. */
        double buildSeconds() const { return buildSeconds_; }
        /** The guide's memory: its arrays, and the peak of Dijkstra's queue during the build, bytes. */
        std::size_t memoryBytes() const { return memoryBytes_; }

        /** Travel of the robots between two poses: |dc| + (separation / 2) |dheading|, px. */
        static double travel(const PairPose &a, const PairPose &b);

    private:
        /** A lattice edge: the step in x, y and heading bin, its travel and its sweep (how far any point moves). */
        struct Offset
        {
            int dx;
            int dy;
            int dk;
            double travel;
            double sweep;
        };
        static constexpr std::size_t kNoCell = static_cast<std::size_t>(-1);

        /** A cell's cost-to-go (px, infinity until reached) and clearance (px, NaN until computed), side by side. */
        struct Node
        {
            float cost;
            float clearance;
        };

        // Cells heading-major, x fastest: the 8 neighbours in x and y, most of Dijkstra's edges, lie close.
        std::size_t index(std::size_t ix, std::size_t iy, std::size_t k) const { return (k * ny_ + iy) * nx_ + ix; }
        void decode(std::size_t cell, long &ix, long &iy, std::size_t &k) const
        {
            ix = static_cast<long>(cell % nx_);
            const std::size_t rest = cell / nx_;
            iy = static_cast<long>(rest % ny_);
            k = rest / ny_;
        }
        PairPose poseOf(std::size_t cell) const;
        /** The neighbour of cell (ix, iy, k) along edge `o`, or kNoCell outside the lattice. */
        std::size_t neighbour(long ix, long iy, std::size_t k, const Offset &o) const
        {
            const long jx = ix + o.dx, jy = iy + o.dy;
            if (jx < 0 || jy < 0 || jx >= static_cast<long>(nx_) || jy >= static_cast<long>(ny_))
                return kNoCell;
            return index(jx, jy, (k + headings_ + o.dk) % headings_);
        }
        /**
         * The lattice cells around `pose` into `out`: the 2 x 2 x 2 that enclose it (ring 0) or the 4 x 4 x 4
         * (ring 1), those inside the lattice. @return how many were written. Allocation-free.
         */
        std::size_t cellsNear(const PairPose &pose, int ring, std::array<std::size_t, 64> &out) const;
        /** The cell near `pose` with the least cost-to-go plus travel, or npos. */
        std::size_t bestCellNear(const PairPose &pose, double &value) const;
        void build(const CollisionWorld &world, const PairGuideOptions &options, const std::function<bool()> &stop);
        /** True if the edge between cells a and b, whose sweep is `sweep` px, is certified by their clearances. */
        bool edgeCertified(std::size_t a, std::size_t b, double sweep) const
        {
            return static_cast<double>(nodes_[a].clearance) + nodes_[b].clearance > sweep + 2.0 * margin_;
        }

        PairPose goal_;
        double h_{0.0};
        unsigned int headings_{0};
        std::size_t nx_{0};
        std::size_t ny_{0};
        double x0_{0.0};
        double y0_{0.0};
        double reach_{0.0};
        double margin_{0.0};
        std::array<Offset, 10> offsets_{};
        /** The cells joined to the goal directly, sorted. */
        std::vector<std::size_t> seeds_;
        std::vector<Node> nodes_;
        std::size_t reached_{0};
        bool complete_{true};
        double buildSeconds_{0.0};
        std::size_t memoryBytes_{0};
    };
}  // namespace twinmcs
