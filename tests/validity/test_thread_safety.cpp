// SPDX-License-Identifier: BSD-3-Clause
// Thread safety of the planner-side checks: the exact validity checker (isValid, clearance) and the certified
// motion validator (checkMotion, with and without the last valid state) give the same answers, bit for bit,
// when 4 threads query one SpaceInformation at once (3 rounds) as when one thread asks alone. Each thread goes
// through the same items in its own shuffled order, so the queries interleave differently in every thread.
//
// OMPL's motion counters (valid_ and invalid_, plain members of OMPL's base class that every checkMotion()
// increments) lose no counts either: each round adds exactly two checks per motion and thread. The threads run
// under ThreadSanitizer too (scripts/test-tsan.sh), which found those increments racing before they were serialised.
#define BOOST_TEST_MODULE thread_safety
#include "../TestScale.h"

#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace twinmcs
{
    namespace
    {
        // Scaled by TWINMCS_TEST_SCALE (tests/TestScale.h; the sanitizer suite runs a quarter).
        const std::size_t kStates = twinmcs_test::scaledTrials(20000, 2000);
        const std::size_t kMotions = twinmcs_test::scaledTrials(5000, 500);
        constexpr unsigned int kThreads = 4;
        /** Rounds of concurrent answering, each with fresh shuffles. */
        constexpr unsigned int kRounds = 3;
        /** Largest distance in the state space between the two ends of a motion (about one planner step). */
        constexpr double kMotionLength = 25.0;

        struct Seeded
        {
            Seeded()
            {
                ompl::RNG::setSeed(31337);
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            }
        };
        const Seeded seeded;

        /** The answers for one item: a state (valid, clearance) or a motion (the other fields). */
        struct Answer
        {
            bool valid{false};
            double clearance{0.0};
            bool motionValid{false};
            bool motionValidWithLast{false};
            double lastFraction{0.0};
            std::vector<double> lastState;
        };

        bool sameBits(double a, double b)
        {
            return std::memcmp(&a, &b, sizeof(double)) == 0;
        }

        bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
        {
            return a.size() == b.size() &&
                   (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
        }

        bool identical(const Answer &a, const Answer &b)
        {
            return a.valid == b.valid && sameBits(a.clearance, b.clearance) && a.motionValid == b.motionValid &&
                   a.motionValidWithLast == b.motionValidWithLast && sameBits(a.lastFraction, b.lastFraction) &&
                   sameBits(a.lastState, b.lastState);
        }

        /** The seeded random states and short motions of one scenario, and the queries on them. */
        class Workload
        {
        public:
            explicit Workload(const std::string &file) : setup_(loadScenario(file)), si_(setup_.spaceInformation())
            {
                const ompl::base::StateSamplerPtr sampler = si_->allocStateSampler();
                for (std::size_t k = 0; k < kStates; ++k)
                {
                    states_.push_back(si_->allocState());
                    sampler->sampleUniform(states_.back());
                }
                ompl::RNG rng;
                const PairStateView &view = setup_.view();
                for (std::size_t k = 0; k < kMotions; ++k)
                {
                    // Mostly from a valid state (the validator's precondition), so that motions advance far.
                    ompl::base::State *a = si_->allocState(), *b = si_->allocState();
                    for (int attempt = 0; attempt < 100; ++attempt)
                    {
                        sampler->sampleUniform(a);
                        if (si_->isValid(a))
                            break;
                    }
                    sampler->sampleUniformNear(b, a, kMotionLength);
                    si_->enforceBounds(b);
                    if (view.timed())
                    {
                        // Forward in time, sometimes faster than the speed limit allows (refused outright).
                        PairStateView::Poses from, to;
                        view.read(a, from);
                        view.read(b, to);
                        double needed = 0.0;
                        for (std::size_t p = 0; p < view.pairCount(); ++p)
                            needed = std::max(needed, PairTrajectory::minimumDuration(
                                                          from[p], to[p], setup_.scenario().robot().maxSpeed()));
                        view.setTime(b, view.time(a) + 0.01 + needed * rng.uniformReal(0.8, 3.0));
                    }
                    motions_.emplace_back(a, b);
                }
            }

            ~Workload()
            {
                for (ompl::base::State *s : states_)
                    si_->freeState(s);
                for (auto &[a, b] : motions_)
                {
                    si_->freeState(a);
                    si_->freeState(b);
                }
            }

            Workload(const Workload &) = delete;
            Workload &operator=(const Workload &) = delete;

            std::size_t size() const { return states_.size() + motions_.size(); }
            /** The number of state items (the first ones). */
            std::size_t stateCount() const { return states_.size(); }
            /** True if the states carry time (moving obstacles). */
            bool timed() const { return setup_.timed(); }

            /** Answers item k (states first, then motions); `scratch` receives the last valid state. */
            Answer answer(std::size_t k, ompl::base::State *scratch) const
            {
                Answer out;
                if (k < states_.size())
                {
                    out.valid = si_->isValid(states_[k]);
                    out.clearance = si_->getStateValidityChecker()->clearance(states_[k]);
                    return out;
                }
                const auto &[a, b] = motions_[k - states_.size()];
                out.motionValid = si_->checkMotion(a, b);
                std::pair<ompl::base::State *, double> last(scratch, -1.0);
                out.motionValidWithLast = si_->checkMotion(a, b, last);
                if (!out.motionValidWithLast)
                {
                    out.lastFraction = last.second;
                    si_->getStateSpace()->copyToReals(out.lastState, scratch);
                }
                return out;
            }

            /** Answers every item in `order`, storing answer k at index k. */
            std::vector<Answer> answerAll(const std::vector<std::size_t> &order) const
            {
                std::vector<Answer> out(size());
                ompl::base::State *scratch = si_->allocState();
                for (std::size_t k : order)
                    out[k] = answer(k, scratch);
                si_->freeState(scratch);
                return out;
            }

            /** OMPL's counts of valid and invalid motions checked so far. */
            std::pair<unsigned int, unsigned int> motionCounts() const
            {
                const auto &validator = si_->getMotionValidator();
                return {validator->getValidMotionCount(), validator->getInvalidMotionCount()};
            }

            std::size_t validStates() const
            {
                return static_cast<std::size_t>(std::count_if(
                    states_.begin(), states_.end(), [this](const ompl::base::State *s) { return si_->isValid(s); }));
            }

        private:
            ScenarioSetup setup_;
            ompl::base::SpaceInformationPtr si_;
            std::vector<ompl::base::State *> states_;
            std::vector<std::pair<ompl::base::State *, ompl::base::State *>> motions_;
        };

        /** One round: kThreads threads, each in its own shuffled order, against the single-threaded answers. */
        void concurrentRound(const Workload &work, const std::vector<std::size_t> &inOrder,
                             const std::vector<Answer> &reference, unsigned int round)
        {
            std::vector<std::vector<std::size_t>> orders(kThreads, inOrder);
            for (unsigned int t = 0; t < kThreads; ++t)
                std::shuffle(orders[t].begin(), orders[t].end(), std::mt19937(1000 * (round + 1) + t));
            const auto countsBefore = work.motionCounts();
            std::vector<std::vector<Answer>> answers(kThreads);
            std::atomic<unsigned int> ready{0};
            std::vector<std::thread> threads;
            for (unsigned int t = 0; t < kThreads; ++t)
                threads.emplace_back([&, t] {
                    // Start together, so that the threads really overlap.
                    ready.fetch_add(1);
                    while (ready.load() < kThreads)
                        std::this_thread::yield();
                    answers[t] = work.answerAll(orders[t]);
                });
            for (std::thread &thread : threads)
                thread.join();
            // Every check counted: two per motion (with and without the last valid state) in every thread.
            std::size_t validMotions = 0;
            for (const Answer &a : reference)
                validMotions += a.motionValid ? 1 : 0;
            const std::size_t motions = work.size() - work.stateCount();
            const auto countsAfter = work.motionCounts();
            BOOST_TEST(countsAfter.first - countsBefore.first == 2 * kThreads * validMotions);
            BOOST_TEST(countsAfter.second - countsBefore.second == 2 * kThreads * (motions - validMotions));

            for (unsigned int t = 0; t < kThreads; ++t)
            {
                std::size_t mismatches = 0, first = work.size();
                for (std::size_t k = 0; k < work.size(); ++k)
                    if (!identical(answers[t][k], reference[k]))
                    {
                        ++mismatches;
                        first = std::min(first, k);
                    }
                BOOST_CHECK_MESSAGE(mismatches == 0, "round " << round << ", thread " << t << " differs from the "
                                                              << "single-threaded answers on " << mismatches
                                                              << " items, first item " << first);
            }
        }

        /**
         * Answers single-threaded, then kRounds times from kThreads threads at once, and requires identical
         * answers. @param timed whether the scenario must give space-time states.
         */
        void concurrentAnswersMatch(const std::string &file, bool timed)
        {
            const Workload work(file);
            BOOST_REQUIRE_EQUAL(work.timed(), timed);
            std::vector<std::size_t> inOrder(work.size());
            std::iota(inOrder.begin(), inOrder.end(), std::size_t{0});
            const std::vector<Answer> reference = work.answerAll(inOrder);

            std::size_t validMotions = 0;
            for (const Answer &a : reference)
                validMotions += a.motionValid ? 1 : 0;
            const std::size_t validStates = work.validStates();
            BOOST_TEST_MESSAGE(file << ": " << validStates << " of " << kStates << " states valid, " << validMotions
                                    << " of " << kMotions << " motions valid");
            // The mix the comparison means something on: both answers common among the states and among the
            // motions (each at least a tenth), so that a thread answering "valid" or "invalid" throughout, or
            // a motion check that stops at once, could not match the single-threaded answers by chance.
            BOOST_TEST(validStates >= kStates / 10);
            BOOST_TEST(kStates - validStates >= kStates / 10);
            BOOST_TEST(validMotions >= kMotions / 10);
            BOOST_TEST(kMotions - validMotions >= kMotions / 10);
            for (unsigned int round = 0; round < kRounds; ++round)
                concurrentRound(work, inOrder, reference, round);
        }
    }  // namespace

    BOOST_AUTO_TEST_CASE(concurrentQueriesMatchOnMovingObstacles)
    {
        concurrentAnswersMatch("scenarios/paper-dynamic-12.yaml", true);
    }

    BOOST_AUTO_TEST_CASE(concurrentQueriesMatchOnStaticObstacles)
    {
        concurrentAnswersMatch("scenarios/paper-static-15.yaml", false);
    }
}  // namespace twinmcs
