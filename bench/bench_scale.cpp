// SPDX-License-Identifier: BSD-3-Clause
// How twinmcs scales with the size of the world: for generated worlds with 10, 100, 1,000 and 10,000
// obstacles and 1, 2, 4 and 8 pairs, the time to build the scenario and its ScenarioSetup, to write it as
// YAML and load it back, state and certified motion checks per second, planning with each planner of --planners
// (default: joint rrtconnect and twin-mcs, prioritized rrtconnect, twin-mcs and strrtstar; status, time, and
// whether PlanValidator accepts the plan), and the process's peak RSS. Prints a Markdown
// table on standard output, progress on standard error:
//   build/bench/bench_scale [--min-obstacles N] [--max-obstacles N] [--min-pairs P] [--max-pairs P]
//                           [--planners A,B,...] [--time-limit S] [--state-checks N] [--motion-checks N] [--seed N]
// Worlds: the paper's 550 x 400 px world scaled by sqrt(obstacles / 10) in both directions, so the obstacle
// density stays that of the paper's 10-obstacle world; circles, rotated rectangles and small star-shaped
// polygons of the paper's sizes, drawn with a fixed seed, none within 100 px of the left and right edges,
// where the pairs start (left) and end (right), their order reversed so that their paths cross.
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/io/ScenarioWriter.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>
#include <twinmcs/worlds/WorldGenerator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    namespace
    {
        /** Times each load-time figure is measured; the table shows the best. */
        constexpr int kRepeats = 3;

        /** What to run: every obstacle count and pair count up to the maxima. */
        struct Options
        {
            std::size_t minObstacles{10};
            std::size_t maxObstacles{10000};
            std::size_t minPairs{1};
            std::size_t maxPairs{8};
            /** The planners of the table's planning columns, in order. */
            std::vector<std::string> planners{"rrtconnect", "twin-mcs", "prioritized:rrtconnect", "prioritized:twin-mcs",
                                              "prioritized:strrtstar"};
            double timeLimit{30.0};
            std::size_t stateChecks{200000};
            std::size_t motionChecks{5000};
            std::uint32_t seed{1};
        };

        using Clock = std::chrono::steady_clock;

        double millisecondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        }

        /** The process's peak resident set size so far, MiB (getrusage). */
        double peakRssMiB()
        {
            rusage usage{};
            getrusage(RUSAGE_SELF, &usage);
            return static_cast<double>(usage.ru_maxrss) / 1024.0;
        }

        /** The generated world with `obstacles` obstacles and `pairs` pairs: `twinmcs generate scale` (src/worlds). */
        Scenario generateWorld(std::size_t obstacles, std::size_t pairs, std::uint32_t seed)
        {
            WorldRequest request;
            request.kind = "scale";
            request.seed = seed;
            request.obstacles = obstacles;
            request.pairs = pairs;
            return twinmcs::generateWorld(request).scenario;
        }

        /** True if the two scenarios hold the same obstacles, bit for bit (the YAML round trip lost nothing). */
        bool sameObstacles(const Scenario &a, const Scenario &b)
        {
            if (a.obstacles().size() != b.obstacles().size())
                return false;
            for (std::size_t k = 0; k < a.obstacles().size(); ++k)
            {
                const Obstacle &x = a.obstacles()[k], &y = b.obstacles()[k];
                if (x.shape() != y.shape() || x.center() != y.center() || x.radius() != y.radius() ||
                    x.size() != y.size() || x.angle() != y.angle() || x.outline() != y.outline())
                    return false;
            }
            return true;
        }

        /** One row of the table. */
        struct Row
        {
            std::size_t obstacles{0}, pairs{0};
            double width{0.0}, height{0.0};
            double buildMs{0.0}, setupMs{0.0};
            double yamlKiB{0.0}, yamlWriteMs{0.0}, yamlLoadMs{0.0};
            bool yamlSame{false};
            double stateChecksPerSecond{0.0}, validStateShare{0.0};
            double motionChecksPerSecond{0.0}, validMotionShare{0.0};
            std::vector<std::string> plans;
            double peakRss{0.0};
        };

        /** State checks per second over `checks` checks, cycling through uniformly sampled states. */
        void measureStateChecks(const ScenarioSetup &setup, std::size_t checks, Row &row)
        {
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
            const ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
            std::vector<ompl::base::State *> states(std::min<std::size_t>(checks, 10000));
            for (ompl::base::State *&s : states)
            {
                s = si->allocState();
                sampler->sampleUniform(s);
            }
            std::size_t valid = 0;
            const Clock::time_point start = Clock::now();
            for (std::size_t k = 0; k < checks; ++k)
                valid += si->isValid(states[k % states.size()]) ? 1 : 0;
            const double ms = millisecondsSince(start);
            row.stateChecksPerSecond = static_cast<double>(checks) / (ms / 1000.0);
            row.validStateShare = static_cast<double>(valid) / static_cast<double>(checks);
            for (ompl::base::State *s : states)
                si->freeState(s);
        }

        /** Certified motion checks per second on short motions (25 in state-space distance) from valid states. */
        void measureMotionChecks(const ScenarioSetup &setup, std::size_t count, Row &row)
        {
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
            const ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
            std::vector<std::pair<ompl::base::State *, ompl::base::State *>> motions;
            for (std::size_t k = 0; k < count; ++k)
            {
                ompl::base::State *a = si->allocState(), *b = si->allocState();
                for (int attempt = 0; attempt < 1000; ++attempt)
                {
                    sampler->sampleUniform(a);
                    if (si->isValid(a))
                        break;
                }
                sampler->sampleUniformNear(b, a, 25.0);
                si->enforceBounds(b);
                motions.emplace_back(a, b);
            }
            std::size_t valid = 0;
            const Clock::time_point start = Clock::now();
            for (const auto &[a, b] : motions)
                valid += si->checkMotion(a, b) ? 1 : 0;
            const double ms = millisecondsSince(start);
            row.motionChecksPerSecond = static_cast<double>(count) / (ms / 1000.0);
            row.validMotionShare = static_cast<double>(valid) / static_cast<double>(count);
            for (auto &[a, b] : motions)
            {
                si->freeState(a);
                si->freeState(b);
            }
        }

        /** "status, time s, valid|INVALID" for one planning run through planScenario. */
        std::string planWith(const Scenario &scenario, const PlanValidator &validator, const std::string &planner,
                             const Options &options)
        {
            PlanRequest request;
            request.planner = planner;
            request.seed = options.seed;
            request.timeLimit = options.timeLimit;
            const Plan plan = planScenario(scenario, request);
            std::ostringstream out;
            out << toString(plan.status) << ", " << std::fixed << std::setprecision(2) << plan.planningTime << " s";
            if (plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate)
                out << (validator.validate(plan).empty() ? ", valid" : ", INVALID");
            return out.str();
        }

        Row measure(std::size_t obstacles, std::size_t pairs, const Options &options,
                    const std::filesystem::path &yamlFile)
        {
            Row row;
            row.obstacles = obstacles;
            row.pairs = pairs;
            // Load times are the best of kRepeats, against the noise of a shared machine.
            row.buildMs = row.setupMs = row.yamlWriteMs = row.yamlLoadMs = std::numeric_limits<double>::infinity();
            std::unique_ptr<const ScenarioSetup> setupPtr;
            for (int repeat = 0; repeat < kRepeats; ++repeat)
            {
                const Clock::time_point built = Clock::now();
                const Scenario generated = generateWorld(obstacles, pairs, options.seed);
                const Clock::time_point setupStart = Clock::now();
                setupPtr = std::make_unique<const ScenarioSetup>(generated);
                row.setupMs = std::min(row.setupMs, millisecondsSince(setupStart));
                row.buildMs = std::min(row.buildMs, millisecondsSince(built));
            }
            const ScenarioSetup &setup = *setupPtr;
            const Scenario &scenario = setup.scenario();
            row.width = scenario.bounds().width();
            row.height = scenario.bounds().height();

            for (int repeat = 0; repeat < kRepeats; ++repeat)
            {
                const Clock::time_point written = Clock::now();
                {
                    const std::string yaml = writeScenarioYaml(scenario);
                    std::ofstream file(yamlFile, std::ios::binary | std::ios::trunc);
                    file << yaml;
                    row.yamlKiB = static_cast<double>(yaml.size()) / 1024.0;
                }
                row.yamlWriteMs = std::min(row.yamlWriteMs, millisecondsSince(written));
                const Clock::time_point loaded = Clock::now();
                const Scenario back = loadScenario(yamlFile.string());
                const ScenarioSetup backSetup(back);
                row.yamlLoadMs = std::min(row.yamlLoadMs, millisecondsSince(loaded));
                row.yamlSame = sameObstacles(scenario, back);
            }

            measureStateChecks(setup, options.stateChecks, row);
            measureMotionChecks(setup, options.motionChecks, row);
            const PlanValidator validator(scenario);
            for (const std::string &planner : options.planners)
            {
                std::cerr << "bench_scale:   " << planner << "\n";
                row.plans.push_back(planWith(scenario, validator, planner, options));
            }
            row.peakRss = peakRssMiB();
            return row;
        }

        void printTable(const std::vector<Row> &rows, const Options &options)
        {
            std::printf("| obstacles | pairs | world (px) | build + setup (ms) | of which setup (ms) | YAML (KiB) | "
                        "YAML write (ms) | YAML load + setup (ms) | state checks/s (valid) | "
                        "motion checks/s (valid) |");
            for (const std::string &planner : options.planners)
                std::printf(" %s |", planner.c_str());
            std::printf(" peak RSS (MiB) |\n|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|");
            for (std::size_t k = 0; k < options.planners.size(); ++k)
                std::printf("---|");
            std::printf("---:|\n");
            for (const Row &r : rows)
            {
                std::printf("| %zu | %zu | %.0f x %.0f | %.2f | %.2f | %.0f | %.2f | %.2f%s | %.0fk (%.0f %%) | "
                            "%.1fk (%.0f %%) |",
                            r.obstacles, r.pairs, r.width, r.height, r.buildMs, r.setupMs, r.yamlKiB, r.yamlWriteMs,
                            r.yamlLoadMs, r.yamlSame ? "" : " (differs!)", r.stateChecksPerSecond / 1000.0,
                            100.0 * r.validStateShare, r.motionChecksPerSecond / 1000.0, 100.0 * r.validMotionShare);
                for (const std::string &plan : r.plans)
                    std::printf(" %s |", plan.c_str());
                std::printf(" %.1f |\n", r.peakRss);
            }
            std::printf("\nTime limit %.0f s per plan, seed %u, %zu state checks and %zu motion checks per row; "
                        "load times are the best of %d. Planning times are planScenario's (its own ScenarioSetup included); peak RSS is the "
                        "process's high-water mark so far (rows run in table order). YAML round trips are exact unless "
                        "marked.\n",
                        options.timeLimit, static_cast<unsigned int>(options.seed), options.stateChecks,
                        options.motionChecks, kRepeats);
        }

        /** Parses the command line; false (after a message) on a bad one. */
        bool parse(int argc, char **argv, Options &options)
        {
            for (int k = 1; k < argc; ++k)
            {
                const std::string key = argv[k];
                if (k + 1 >= argc)
                {
                    std::cerr << "bench_scale: " << key << " needs a value\n";
                    return false;
                }
                const std::string value = argv[++k];
                try
                {
                    if (key == "--max-obstacles")
                        options.maxObstacles = std::stoul(value);
                    else if (key == "--min-obstacles")
                        options.minObstacles = std::stoul(value);
                    else if (key == "--max-pairs")
                        options.maxPairs = std::stoul(value);
                    else if (key == "--min-pairs")
                        options.minPairs = std::stoul(value);
                    else if (key == "--planners")
                    {
                        options.planners.clear();
                        std::stringstream list(value);
                        for (std::string name; std::getline(list, name, ',');)
                        {
                            PlannerRegistry::builtIn().find(name);
                            options.planners.push_back(name);
                        }
                    }
                    else if (key == "--time-limit")
                        options.timeLimit = std::stod(value);
                    else if (key == "--state-checks")
                        options.stateChecks = std::stoul(value);
                    else if (key == "--motion-checks")
                        options.motionChecks = std::stoul(value);
                    else if (key == "--seed")
                        options.seed = static_cast<std::uint32_t>(std::stoul(value));
                    else
                    {
                        std::cerr << "bench_scale: unknown option " << key << "\n";
                        return false;
                    }
                }
                catch (const std::exception &)
                {
                    std::cerr << "bench_scale: bad value for " << key << ": " << value << "\n";
                    return false;
                }
            }
            if (options.maxPairs == 0 || options.maxPairs > 16 || options.minPairs == 0 || options.minObstacles < 10 ||
                options.planners.empty() || options.stateChecks == 0 ||
                options.motionChecks == 0 || options.seed == 0 || !(options.timeLimit > 0.0))
            {
                std::cerr << "bench_scale: pairs must be 1..16, at least 10 obstacles, counts, seed and time limit positive, "
                             "some planners\n";
                return false;
            }
            return true;
        }

        int run(int argc, char **argv)
        {
            Options options;
            if (!parse(argc, argv, options))
            {
                std::cerr << "usage: bench_scale [--min-obstacles N] [--max-obstacles N] [--min-pairs P] [--max-pairs P] "
                             "[--planners A,B,...] [--time-limit S] [--state-checks N] [--motion-checks N] [--seed N]\n";
                return 2;
            }
            // Seeded before any OMPL generator exists. planScenario seeds OMPL again for every plan, which OMPL
            // allows but calls not deterministic once generators exist (its error message is silenced here):
            // the table reports timings and outcomes, not reproducible plans.
            ompl::RNG::setSeed(options.seed);
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            const std::filesystem::path yamlFile =
                std::filesystem::temp_directory_path() / ("bench_scale-" + std::to_string(getpid()) + ".yaml");
            std::vector<Row> rows;
            for (std::size_t obstacles = 10; obstacles <= options.maxObstacles; obstacles *= 10)
                for (std::size_t pairs = 1; pairs <= options.maxPairs; pairs *= 2)
                {
                    if (obstacles < options.minObstacles || pairs < options.minPairs)
                        continue;
                    std::cerr << "bench_scale: " << obstacles << " obstacles, " << pairs << " pairs\n";
                    rows.push_back(measure(obstacles, pairs, options, yamlFile));
                }
            std::filesystem::remove(yamlFile);
            printTable(rows, options);
            return 0;
        }
    }  // namespace
}  // namespace twinmcs

int main(int argc, char **argv)
{
    try
    {
        return twinmcs::run(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << "bench_scale: " << e.what() << "\n";
        return 1;
    }
}
