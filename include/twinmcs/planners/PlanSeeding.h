// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <functional>

namespace twinmcs
{
    /**
     * The random seeds of one plan, the same in any process and any thread, also while other plans run in
     * other threads.
     *
     * OMPL seeds every ompl::RNG it makes from one process-wide generator, in the order the RNGs are made
     * (RNG::setSeed sets that generator's seed; it only gives repeatable seeds if nothing else makes RNGs
     * meanwhile). `twinmcs plan` calls planScenario once per process, so its plan gets the seeds s0, s1, ... of
     * the generator's stream for its seed, in the order its setup, planner, samplers and recoveries make RNGs.
     * A PlanSeeding gives a plan exactly those seeds wherever it runs: all the code that makes RNGs for the
     * plan runs through run(), which holds a process-wide lock, puts OMPL's generator at this plan's position
     * in its stream, and afterwards records how far the generator moved. RNGs made later, inside OMPL's
     * planners (samplers allocated in solve(), the RRT-Connect bridge of a step-wise recovery, informed
     * samplers), reach it through seeded(), which ScenarioSetup's sampler allocator, the rejection-sampling
     * objective and StepRecovery call.
     *
     * While a PlanSeeding exists, seeded() on the thread that made it runs through it. Setting OMPL's seed
     * again makes OMPL log an error ("Random number generation already started"); run() silences OMPL's log
     * for that one call.
     */
    class PlanSeeding
    {
    public:
        /**
         * The seeding of a plan whose generator stream is that of `seed`; in use on this thread until
         * destroyed (then the one it replaced, if any, is in use again).
         * @throws ompl::Exception if seed is 0, which OMPL does not accept.
         */
        explicit PlanSeeding(std::uint_fast32_t seed);
        ~PlanSeeding();
        PlanSeeding(const PlanSeeding &) = delete;
        PlanSeeding &operator=(const PlanSeeding &) = delete;

        /**
         * Runs `make` (code that makes this plan's RNGs) with OMPL's generator at this plan's position in its
         * stream, under the process-wide lock, and moves the position on by the seeds `make` took. A call
         * from inside `make` runs directly.
         * If other code made OMPL RNGs without the lock meanwhile (code that does not use seeded()), the
         * position is lost: OMPL's log warns, and the position stays where it was.
         * @throws whatever `make` throws (the position is still moved on).
         */
        void run(const std::function<void()> &make);

        /**
         * Runs `make` through run() of the seeding in use on this thread; if there is none, under the
         * process-wide lock only (so that it never makes RNGs while another thread's plan makes its own).
         */
        static void seeded(const std::function<void()> &make);

        /** The seed of the stream. */
        std::uint_fast32_t seed() const { return seed_; }

        /** How many seeds of the stream the plan's RNGs have taken so far. */
        unsigned long position() const { return position_; }

    private:
        /** Puts OMPL's generator at position_ of the stream. */
        void moveGeneratorToPosition() const;
        /** Moves position_ to the generator's position, found by the seed one more RNG takes. */
        void followGenerator();

        std::uint_fast32_t seed_;
        unsigned long position_{0};
        unsigned int depth_{0};
        PlanSeeding *replaced_;
    };
}  // namespace twinmcs
