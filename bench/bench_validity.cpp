// SPDX-License-Identifier: BSD-3-Clause
// State checks and certified motion checks per second on the paper world with its 10 obstacles and with
// 1000 obstacles, so that the growth of the cost with the obstacle count is visible:
//   build/bench/bench_validity            (run from the repository root)
// The `per_s` counters are rates; compare the 1000-obstacle rows with the 10-obstacle rows of the same run.
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

namespace
{
    using namespace twinmcs;

    // The paper world (bounds, robots, stick, pairs) with `count` obstacles: the paper's 10 from
    // scenarios/paper-static-10.yaml, or that many small discs and squares scattered with a fixed seed.
    Scenario paperWorld(std::size_t count)
    {
        const Scenario paper = loadScenario("scenarios/paper-static-10.yaml");
        if (count == paper.obstacles().size())
            return paper;
        ompl::RNG rng(1234);
        std::vector<Obstacle> obstacles;
        const WorldBounds &b = paper.bounds();
        for (std::size_t k = 0; k < count; ++k)
        {
            const Vec2 c(rng.uniformReal(b.xmin() + 60, b.xmax() - 60), rng.uniformReal(b.ymin() + 20, b.ymax() - 20));
            if (k % 2 == 0)
                obstacles.push_back(Obstacle::circle(c, rng.uniformReal(0.5, 1.5)));
            else
                obstacles.push_back(Obstacle::rectangle(c, Vec2(2.0, 2.0), rng.uniformReal(0, 3)));
        }
        return Scenario(paper.name() + "-" + std::to_string(count), b, paper.robot(), paper.stick(),
                        paper.goalTolerance(), obstacles, paper.pairs());
    }

    struct Fixture
    {
        explicit Fixture(std::size_t obstacles) : setup(paperWorld(obstacles))
        {
            const auto &si = setup.spaceInformation();
            auto sampler = si->allocStateSampler();
            for (int k = 0; k < 2000; ++k)
            {
                states.push_back(si->allocState());
                sampler->sampleUniform(states.back());
            }
            // Short motions between valid states, about one Twin-MCS step (20 px) long.
            for (int k = 0; k < 4000 && motionStarts.size() < 500; ++k)
            {
                ompl::base::State *a = si->allocState(), *b = si->allocState();
                sampler->sampleUniform(a);
                sampler->sampleUniformNear(b, a, 20.0);
                si->enforceBounds(b);
                if (si->isValid(a) && si->isValid(b))
                {
                    motionStarts.push_back(a);
                    motionEnds.push_back(b);
                }
                else
                {
                    si->freeState(a);
                    si->freeState(b);
                }
            }
        }
        ScenarioSetup setup;
        std::vector<ompl::base::State *> states, motionStarts, motionEnds;
    };

    Fixture &fixture(std::size_t obstacles)
    {
        static Fixture ten(10), thousand(1000);
        return obstacles == 10 ? ten : thousand;
    }

    void stateChecks(benchmark::State &state)
    {
        Fixture &f = fixture(static_cast<std::size_t>(state.range(0)));
        const auto &si = f.setup.spaceInformation();
        std::size_t k = 0, valid = 0;
        for (auto _ : state)
        {
            valid += si->isValid(f.states[k]) ? 1 : 0;
            k = (k + 1) % f.states.size();
        }
        benchmark::DoNotOptimize(valid);
        state.counters["state_checks_per_s"] =
            benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    }

    void motionChecks(benchmark::State &state)
    {
        Fixture &f = fixture(static_cast<std::size_t>(state.range(0)));
        const auto &si = f.setup.spaceInformation();
        std::size_t k = 0, valid = 0;
        for (auto _ : state)
        {
            valid += si->checkMotion(f.motionStarts[k], f.motionEnds[k]) ? 1 : 0;
            k = (k + 1) % f.motionStarts.size();
        }
        benchmark::DoNotOptimize(valid);
        state.counters["motion_checks_per_s"] =
            benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
        state.counters["motions_in_pool"] = static_cast<double>(f.motionStarts.size());
    }

    void clearanceQueries(benchmark::State &state)
    {
        Fixture &f = fixture(static_cast<std::size_t>(state.range(0)));
        const auto checker = f.setup.spaceInformation()->getStateValidityChecker();
        std::size_t k = 0;
        double sum = 0.0;
        for (auto _ : state)
        {
            sum += checker->clearance(f.states[k]);
            k = (k + 1) % f.states.size();
        }
        benchmark::DoNotOptimize(sum);
        state.counters["clearances_per_s"] =
            benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    }
}  // namespace

BENCHMARK(stateChecks)->Arg(10)->Arg(1000);
BENCHMARK(motionChecks)->Arg(10)->Arg(1000);
BENCHMARK(clearanceQueries)->Arg(10)->Arg(1000);

int main(int argc, char **argv)
{
    ompl::RNG::setSeed(99);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
