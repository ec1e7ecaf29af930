// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <functional>

namespace twinmcs
{
    /**
     * Anytime improvement of a path that is counted in steps (docs/algorithms.md, "Anytime improvement"): rounds
     * of random shortcuts (two random points of the path, by length, joined straight when the motion validator
     * accepts the motion and the objective's cost falls: Geraerts & Overmars 2007, Hauser & Ng-Thow-Hing 2010,
     * as OMPL's PathSimplifier::shortcutPath does, here drawn from the caller's generator so that a seeded
     * planner gives the same path), each result cut again into steps no longer than the step size and checked
     * whole. A round that brings no better cost is a miss. On a compound space (several robot pairs) a round
     * also makes partial shortcuts (setPartial()): one subspace's component is straightened between two states
     * while the others keep their motions (Geraerts & Overmars 2007, OMPL's PathSimplifier::partialShortcutPath),
     * so that one pair's detour can be cut where the other pair's path has a corner.
     */
    class PathImprover
    {
    public:
        /**
         * @param si the problem's space information; @param objective the cost that "better" means;
         * @param stepSize the longest step, in the state space's distance (> 0).
         * @throws ompl::Exception if si or the objective is null or the step is not finite and > 0.
         */
        PathImprover(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
                     double stepSize);

        /**
         * Improves `path` (valid; its first and last states stay) until `ptc` fires, the objective is satisfied
         * by the best cost, or `patience` rounds in a row bring nothing better (or less than kMinGain); `path`
         * ends as the best. Each
         * better path is passed to `better` with its cost as it is found.
         * @return the number of better paths found.
         */
        unsigned int improve(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                             unsigned int patience, ompl::RNG &rng,
                             const std::function<void(const ompl::geometric::PathGeometric &, ompl::base::Cost)> &better) const;

        /**
         * One round of random shortcuts on `path` (as many attempts as it has states, at least 8), polling
         * `ptc`. @return true if the path changed (then its cost under the objective is lower).
         */
        bool shortcut(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                      ompl::RNG &rng) const;

        /**
         * One round of partial shortcuts on `path` (as many attempts as it has states, at least 8), polling `ptc`:
         * two states i < j - 1 and one subspace drawn at random, that subspace's component of the states between
         * them replaced by the interpolation between its values at i and j (evenly by index), kept when the
         * objective's cost falls and the validator accepts every state and motion between i and j. Does nothing
         * on a space that is not compound or has one subspace.
         * @return true if the path changed (then its cost under the objective is lower).
         */
        bool partialShortcut(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                             ompl::RNG &rng) const;
        /** True (default): every round also makes partial shortcuts; false: whole-state shortcuts only. */
        void setPartial(bool partial) { partial_ = partial; }
        /** See setPartial(). */
        bool getPartial() const { return partial_; }

        /**
         * Cuts every segment of `path` into equal pieces no longer than `stepSize` in the space's distance (a
         * segment shorter than kSame is dropped), each
         * piece checked again with the motion validator (a segment whose pieces it does not accept is kept whole:
         * it accepted the segment). Every state is put back within the space's bounds (a goal sample may hold
         * its heading a rounding error past pi).
         */
        static void cutIntoSteps(const ompl::base::SpaceInformationPtr &si, ompl::geometric::PathGeometric &path,
                                 double stepSize);

        /** A round that gains less than this fraction of the cost counts as a miss (its path is still kept). */
        static constexpr double kMinGain = 1e-3;
        /** Random points within this fraction of the path's length from a state are that state. */
        static constexpr double kSnap = 0.01;
        /** States nearer than this (in the space's distance) are one state: no segment joins them. */
        static constexpr double kSame = 1e-9;

    private:
        ompl::base::SpaceInformationPtr si_;
        ompl::base::OptimizationObjectivePtr objective_;
        double stepSize_;
        bool partial_{true};
    };
}  // namespace twinmcs
