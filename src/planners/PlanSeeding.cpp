// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/PlanSeeding.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>
#include <random>

namespace twinmcs
{
    namespace
    {
        /** Held while OMPL's generator is positioned for one plan and that plan makes its RNGs. */
        std::recursive_mutex &seedingMutex()
        {
            static std::recursive_mutex mutex;
            return mutex;
        }

        thread_local PlanSeeding *inUse = nullptr;

        /**
         * OMPL 1.5.2's seed generator (src/ompl/util/src/RandomNumbers.cpp, RNGSeedGenerator): a
         * std::ranlux24_base seeded by RNG::setSeed, drawn through std::uniform_int_distribution<>(1, 10^9), one
         * draw per RNG made.
         */
        class SeedStream
        {
        public:
            explicit SeedStream(std::uint_fast32_t seed) : generator_(seed) {}
            std::uint_fast32_t next() { return static_cast<std::uint_fast32_t>(distribution_(generator_)); }

        private:
            std::ranlux24_base generator_;
            std::uniform_int_distribution<> distribution_{1, 1000000000};
        };

        /** Far more RNGs than one run() makes: not finding the probe's seed by then means the position was lost. */
        constexpr unsigned long kSearchLimit = 1000000;
    }  // namespace

    PlanSeeding::PlanSeeding(std::uint_fast32_t seed) : seed_(seed), replaced_(inUse)
    {
        if (seed == 0)
            throw ompl::Exception("a plan's OMPL seed must be positive, got 0");
        inUse = this;
    }

    PlanSeeding::~PlanSeeding()
    {
        inUse = replaced_;
    }

    void PlanSeeding::run(const std::function<void()> &make)
    {
        const std::lock_guard<std::recursive_mutex> lock(seedingMutex());
        if (depth_ > 0)
        {
            make();
            return;
        }
        moveGeneratorToPosition();
        ++depth_;
        try
        {
            make();
        }
        catch (...)
        {
            --depth_;
            followGenerator();
            throw;
        }
        --depth_;
        followGenerator();
    }

    void PlanSeeding::seeded(const std::function<void()> &make)
    {
        if (inUse != nullptr)
        {
            inUse->run(make);
            return;
        }
        // No plan of this thread: still never while another thread's plan makes its RNGs.
        const std::lock_guard<std::recursive_mutex> lock(seedingMutex());
        make();
    }

    void PlanSeeding::moveGeneratorToPosition() const
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed_);
        ompl::msg::setLogLevel(level);
        for (unsigned long k = 0; k < position_; ++k)
            (void)ompl::RNG();
    }

    void PlanSeeding::followGenerator()
    {
        const std::uint_fast32_t probe = ompl::RNG().getLocalSeed();
        SeedStream stream(seed_);
        for (unsigned long k = 0; k < position_; ++k)
            (void)stream.next();
        for (unsigned long k = position_; k < position_ + kSearchLimit; ++k)
            if (stream.next() == probe)
            {
                position_ = k;
                return;
            }
        // Not found: some code made OMPL RNGs without the lock while make() ran. Planning goes on, from where the
        // stream was; this plan may then differ from the same seed's plan elsewhere.
        OMPL_WARN("PlanSeeding: OMPL random generators were made outside PlanSeeding while a plan made its own; "
                  "plans of seed %lu may not repeat",
                  static_cast<unsigned long>(seed_));
    }
}  // namespace twinmcs
