// SPDX-License-Identifier: BSD-3-Clause
// Deterministic planning budgets for tests: decorators that count every validity check and motion check of a
// ScenarioSetup's space information, and a termination condition that fires after a number of those checks (or
// of its own evaluations), with a wall-clock backstop only against hanging. Shared by the termination test and
// the tests that plan under a budget.
#pragma once

#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <memory>
#include <utility>

namespace twinmcs
{
    namespace test_budget
    {
        /** The validity checks of one planning run, shared by the decorators and the termination condition. */
        struct CheckCounter
        {
            /** Every state check, clearance query and motion check so far (any thread). */
            std::atomic<unsigned long> checks{0};
            /** Evaluations of the termination condition so far (any thread). */
            std::atomic<unsigned long> evaluations{0};
            /** The count of checks when the condition first returned true. */
            std::atomic<unsigned long> firedAt{0};
            std::atomic<bool> fired{false};
            /** Set if the evaluation budget, not the check budget, made the condition fire first. */
            std::atomic<bool> firedOnEvaluations{false};
            /** Set if the wall-clock backstop stopped the planner. */
            std::atomic<bool> backstopFired{false};

            void count() { checks.fetch_add(1, std::memory_order_relaxed); }
        };

        /** A PairValidityChecker that counts its state checks and clearance queries. */
        class CountingValidityChecker : public PairValidityChecker
        {
        public:
            CountingValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                    std::shared_ptr<const CollisionWorld> world, std::shared_ptr<CheckCounter> counter)
              : PairValidityChecker(si, std::move(world)), counter_(std::move(counter))
            {
            }

            using PairValidityChecker::clearance;

            bool isValid(const ompl::base::State *state) const override
            {
                counter_->count();
                return PairValidityChecker::isValid(state);
            }

            double clearance(const ompl::base::State *state) const override
            {
                counter_->count();
                return PairValidityChecker::clearance(state);
            }

        private:
            std::shared_ptr<CheckCounter> counter_;
        };

        /**
         * A motion validator decorator: counts every motion check and forwards it to a CertifiedMotionValidator,
         * which computes its clearances from the world directly and so is not seen by the checker's count.
         */
        class CountingMotionValidator : public ompl::base::MotionValidator
        {
        public:
            CountingMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                    std::shared_ptr<const ompl::base::MotionValidator> inner,
                                    std::shared_ptr<CheckCounter> counter)
              : ompl::base::MotionValidator(si), inner_(std::move(inner)), counter_(std::move(counter))
            {
            }

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
            {
                counter_->count();
                return tally(inner_->checkMotion(s1, s2));
            }

            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override
            {
                counter_->count();
                return tally(inner_->checkMotion(s1, s2, lastValid));
            }

        private:
            bool tally(bool valid) const
            {
                if (valid)
                    ++valid_;
                else
                    ++invalid_;
                return valid;
            }

            std::shared_ptr<const ompl::base::MotionValidator> inner_;
            std::shared_ptr<CheckCounter> counter_;
        };

        /**
         * Replaces the setup's checker by a counting one and its motion validator by a counting decorator of a
         * CertifiedMotionValidator (built after the swap: it requires a PairValidityChecker, which the counting
         * checker is).
         */
        inline void installCounters(const ScenarioSetup &setup, const std::shared_ptr<CheckCounter> &counter)
        {
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
            si->setStateValidityChecker(std::make_shared<CountingValidityChecker>(si, setup.world(), counter));
            si->setMotionValidator(
                std::make_shared<CountingMotionValidator>(si, std::make_shared<CertifiedMotionValidator>(si), counter));
            si->setup();
        }

        /** The budgets of checkBudget(). */
        struct Budget
        {
            /** Checks after which the condition fires. */
            unsigned long checks;
            /** Evaluations of the condition after which it fires (whichever comes first). */
            unsigned long evaluations;
            /** Wall-clock backstop, s: only so that a planner that stops checking fails instead of hanging. */
            double backstopSeconds;
        };

        /**
         * True once more than budget.checks checks were made or the condition was evaluated more than
         * budget.evaluations times (recording the check count the first time), or, as a backstop only, after
         * budget.backstopSeconds (recorded in counter->backstopFired, which a test should require false).
         */
        inline ompl::base::PlannerTerminationCondition checkBudget(const std::shared_ptr<CheckCounter> &counter,
                                                                   const Budget &budget)
        {
            const ompl::time::point started = ompl::time::now();
            return ompl::base::PlannerTerminationCondition([counter, started, budget] {
                const unsigned long n = counter->checks.load();
                const bool onEvaluations = counter->evaluations.fetch_add(1) + 1 > budget.evaluations;
                if (n > budget.checks || onEvaluations)
                {
                    bool expected = false;
                    if (counter->fired.compare_exchange_strong(expected, true))
                    {
                        counter->firedAt.store(n);
                        counter->firedOnEvaluations.store(n <= budget.checks);
                    }
                    return true;
                }
                if (ompl::time::seconds(ompl::time::now() - started) > budget.backstopSeconds)
                {
                    counter->backstopFired.store(true);
                    return true;
                }
                return false;
            });
        }
    }  // namespace test_budget
}  // namespace twinmcs
