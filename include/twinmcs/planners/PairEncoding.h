// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/guide/PairGuide.h>
#include <twinmcs/planners/StepEncoding.h>
#include <twinmcs/planners/StepFitness.h>
#include <twinmcs/validity/PairStateView.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace twinmcs
{
    class PairValidityChecker;

    /**
     * The step encoding of robot pairs (a StickPairStateSpace or MultiPairStateSpace, possibly in space-time,
     * whose checker is a PairValidityChecker): the decision is the next centres of both robots of every pair
     * (4 numbers a pair, all pairs jointly), in the box of +-step_size px per coordinate around the current
     * centres. A decision becomes a state by setting the stick through the two proposed centres, its separation
     * projected into [length - tol, length + tol] (project_separation; off: refused), and scaling the motion so
     * that the robot that moves most moves exactly step_size (full_step; off: at most). A pair within one step
     * of its goal is sent straight to it (its box is the goal). Among moving obstacles every step also advances
     * the time by step_size / max_speed, or longer if the speed limit needs it.
     *
     * The encoding also holds each pair's guide (PairGuide through GuideCache, docs/algorithms.md "Beyond the
     * paper") and its carrot: the farthest pose of the guide's path that a straight certified motion reaches,
     * through which the guided goal term (goal_term = guide) measures the cost-to-go.
     */
    class PairEncoding : public StepEncoding
    {
    public:
        /**
         * @param si the problem's space information (its checker is `checker`); @param checker that checker
         *        (the pairs' geometry and world); @param goalState the goal state
         *        (owned by the caller, outlives the encoding); @param settings and @param fitness the planner's.
         */
        PairEncoding(ompl::base::SpaceInformationPtr si, const PairValidityChecker &checker,
                     const ompl::base::State *goalState, const StepSettings &settings, const StepFitness &fitness);
        ~PairEncoding() override;

        const char *name() const override { return "robot pairs"; }
        unsigned int dimension() const override { return static_cast<unsigned int>(4 * view_.pairCount()); }
        void makeBox(const ompl::base::State *current, const ompl::base::State *previous,
                     StepProblem &problem) override;
        bool decode(const std::vector<double> &x, const ompl::base::State *current,
                    ompl::base::State *out) const override;
        double evaluate(const std::vector<double> &x, const ompl::base::State *current, ompl::base::State *scratch,
                        bool checkMotion, bool &decoded) const override;
        bool goalWithinStep(const ompl::base::State *current) const override;
        /** The sum over the pairs of the guide's cost-to-go (where it reaches) or the robots' goal distances. */
        double progress(const ompl::base::State *state) const override;

        /** The view of the states as pair poses. */
        const PairStateView &view() const { return view_; }
        /** The pair validity checker. */
        const PairValidityChecker &checker() const { return checker_; }
        /** Pair k's goal pose. */
        const PairPose &goalPose(std::size_t k) const { return goalPoses_[k]; }
        /** True if pair k goes straight to its goal in this step (set by makeBox()). */
        bool arrived(std::size_t k) const { return arrived_[k]; }
        /** The robot centres' speed limit on a space-time space (px/s); 0 without time. */
        double maxSpeed() const { return maxSpeed_; }

        /**
         * Holds pair k at `pose` in every decode (its decision variables are ignored) or, with `fixed` false,
         * lets it decode again. makeBox() fixes exactly the pairs that go straight to their goals.
         */
        void fixPair(std::size_t k, bool fixed, const PairPose &pose);

        /**
         * Pair k's next pose when the centres of its robots are proposed at ci and cj (px): see the class.
         * @return false if the proposal is refused (a separation off the tolerance, or no motion at full_step).
         */
        bool proposeMove(const PairPose &from, const Vec2 &ci, const Vec2 &cj, PairPose &to) const;
        /** Among moving obstacles, the time of `to` = that of `from` plus one step's duration; else nothing. */
        void timeStep(const ompl::base::State *from, ompl::base::State *to) const;
        /**
         * Among moving obstacles, `next` = the pairs where they are at `current`, one step later; true if that
         * wait is valid (checked like a motion). False on a space without time.
         */
        bool waitInPlace(const ompl::base::State *current, ompl::base::State *next) const;

        /**
         * Obtains each pair's guide (GuideCache; up to `threads` built at once, only this thread polling `ptc`)
         * with the lattice of `options`, when the goal term, the habitat or the recovery needs one.
         * @return false if `ptc` stopped a build (then there are no guides).
         */
        bool buildGuides(const PairGuideOptions &options, unsigned int threads,
                         const ompl::base::PlannerTerminationCondition &ptc);
        /** The guides (one a pair; empty when none was needed). */
        const std::vector<std::shared_ptr<const PairGuide>> &guides() const { return guides_; }
        /** Memory of the guides, bytes. */
        unsigned long guideBytes() const;
        /**
         * Pair k's guided goal distance at `pose` (through its carrot, px) when the goal term is the guide and
         * pair k has a guide reaching `pose`; infinity otherwise (the caller then uses its straight term).
         */
        double guideCost(std::size_t k, const PairPose &pose) const;
        /** True if every pair not yet within a step of its goal has a guide that reaches it from `state`. */
        bool guidedEverywhere(const ompl::base::State *state) const;

    private:
        /** True if pair k's straight motion to its goal from `current` (the others at `poses`) is valid. */
        bool straightToGoal(const ompl::base::State *current, const PairStateView::Poses &poses, std::size_t k);
        /** Chooses pair k's carrot for this step (see the class); the other pairs where they are. */
        void chooseCarrot(std::size_t k, const ompl::base::State *current, const PairStateView::Poses &poses);
        /** Pair k's pose one step along its guide from `from` into `out`; false if it has no guide there. */
        bool guideHabitat(std::size_t k, const PairPose &from, PairPose &out) const;
        /** True if both robots of a pair at `pose` are within one step of pair k's goal. */
        bool withinStepOfGoal(std::size_t k, const PairPose &pose) const;

        /** Lattice poses of the guide's path that a carrot is looked for along. */
        static constexpr std::size_t kCarrotHorizon = 256;

        ompl::base::SpaceInformationPtr si_;
        const PairValidityChecker &checker_;
        PairStateView view_;
        const StepSettings &settings_;
        const StepFitness &fitness_;
        double length_{0.0};
        double tolerance_{0.0};
        double maxSpeed_{0.0};
        PairStateView::Poses goalPoses_{};
        // Per step (makeBox()): which pairs go straight to their goals or are held, each pair's last move (the
        // smoothness reference), its cost-to-go where it stands and its carrot.
        std::array<bool, PairStateView::kMaxPairs> arrived_{};
        std::array<bool, PairStateView::kMaxPairs> fixed_{};
        PairStateView::Poses fixedPoses_{};
        std::array<Vec2, PairStateView::kMaxPairs> previousMove_{};
        std::array<double, PairStateView::kMaxPairs> fromCost_{};
        std::array<PairPose, PairStateView::kMaxPairs> carrot_{};
        std::array<double, PairStateView::kMaxPairs> carrotCost_{};
        std::array<bool, PairStateView::kMaxPairs> hasCarrot_{};
        std::vector<std::shared_ptr<const PairGuide>> guides_;
        std::vector<PairPose> carrotChain_;
        mutable std::vector<PairPose> chain_;
        /** A state for straight-motion probes (owned). */
        ompl::base::State *probe_;
    };
}  // namespace twinmcs
