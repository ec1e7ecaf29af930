// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: one step's search (joint or prioritised), its box and its fitness, through the encoding.
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <algorithm>

namespace twinmcs
{
    void StepwisePlanner::makeBox(const ompl::base::State *current, StepProblem &problem)
    {
        // The smoothness reference: the state before `current` (the path's last) on the path.
        const ompl::base::State *previous = path_.size() >= 2 ? path_[path_.size() - 2] : nullptr;
        encoding_->makeBox(current, previous, problem);
        problem.maxEvaluations = evaluationsPerStep_;
        // A budget is spent exactly (comparisons at equal cost): no patience beside it.
        problem.patience = evaluationsPerStep_ > 0 ? 0 : stepPatience_;
        problem.skipUnchanged = skipUnchanged_;
    }

    bool StepwisePlanner::takeStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!optimizer_)
            throw ompl::Exception(getName(), "has neither a per-step optimiser nor its own step rule");
        if (pairs_ != nullptr && prioritised_ && pairs_->view().pairCount() > 1)
            return prioritisedStep(current, problem, next, ptc);
        return searchWithMotion(current, problem, next, ptc);
    }

    bool StepwisePlanner::searchWithMotion(const ompl::base::State *current, StepProblem &problem,
                                           ompl::base::State *next, const ompl::base::PlannerTerminationCondition &ptc)
    {
        StepResult result = optimizer_->minimize(problem, rng_, ptc);
        evaluations_ += result.evaluations;
        const bool found = !fitness_.isPenalized(result.fitness) && encoding_->decode(result.best, current, next);
        if (!found || si_->checkMotion(current, next))
            return found;
        // The chosen state is valid but the motion to it is not: search again with the motion checked for
        // every candidate.
        if (ptc)
            return false;
        strictMotion_ = true;
        result = optimizer_->minimize(problem, rng_, ptc);
        evaluations_ += result.evaluations;
        strictMotion_ = false;
        return !fitness_.isPenalized(result.fitness) && encoding_->decode(result.best, current, next) &&
               si_->checkMotion(current, next);
    }

    bool StepwisePlanner::prioritisedStep(const ompl::base::State *current, StepProblem &problem,
                                          ompl::base::State *next, const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Pairs in order: pair k searches its own 4 numbers with the pairs before it at their chosen next
        // poses and the pairs after it where they are; a pair with no feasible candidate stays.
        const PairStateView &view = pairs_->view();
        const std::size_t n = view.pairCount();
        PairStateView::Poses from, chosen;
        view.read(current, from);
        std::array<bool, PairStateView::kMaxPairs> arrived{};
        const StepProblem joint = problem;
        std::size_t searching = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
            arrived[k] = pairs_->arrived(k);
            chosen[k] = arrived[k] ? pairs_->goalPose(k) : from[k];
            searching += arrived[k] ? 0 : 1;
        }
        // An evaluation budget is shared among the pairs that search.
        if (joint.maxEvaluations > 0 && searching > 0)
            problem.maxEvaluations = std::max<std::size_t>(1, joint.maxEvaluations / searching);
        for (std::size_t k = 0; k < n && !ptc; ++k)
        {
            if (arrived[k])
                continue;
            for (std::size_t m = 0; m < n; ++m)
            {
                pairs_->fixPair(m, m != k, chosen[m]);
                const Vec2 c[2] = {chosen[m].robotI(), chosen[m].robotJ()};
                for (std::size_t v = 0; v < 4; ++v)
                {
                    const std::size_t i = 4 * m + v;
                    const double fixedValue = c[v / 2][v % 2];
                    problem.lower[i] = m == k ? joint.lower[i] : fixedValue;
                    problem.upper[i] = m == k ? joint.upper[i] : fixedValue;
                    problem.initial[i] = m == k ? joint.initial[i] : fixedValue;
                }
            }
            // As in the joint step, a valid pose whose motion is refused is searched for again with the motion
            // checked (the pairs before k at their chosen poses, the others still).
            if (searchWithMotion(current, problem, next, ptc))
            {
                PairStateView::Poses decoded;
                view.read(next, decoded);
                chosen[k] = decoded[k];
            }
        }
        view.write(chosen, next);
        view.setTime(next, view.time(current));
        if (!(si_->distance(current, next) > 0.0))
            return false;
        pairs_->timeStep(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }
}  // namespace twinmcs
