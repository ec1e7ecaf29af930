// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchMatrix.h>

#include <twinmcs/model/Version.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/model/NumberText.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        // A number as the setup text shows it (an ostream's default format).
        std::string numberText(double value)
        {
            std::ostringstream out;
            out << value;
            return out.str();
        }

        void require(bool condition, const std::string &what)
        {
            if (!condition)
                throw ompl::Exception("BenchMatrix", what);
        }
    }  // namespace

    BenchMatrix::BenchMatrix(std::vector<std::string> scenarioFiles, std::vector<Scenario> scenarios,
                             BenchMatrixSettings settings)
      : scenarioFiles_(std::move(scenarioFiles)), scenarios_(std::move(scenarios)), settings_(std::move(settings))
    {
        require(!scenarios_.empty(), "a bench needs at least one scenario");
        require(scenarioFiles_.size() == scenarios_.size(),
                "there are " + std::to_string(scenarioFiles_.size()) + " scenario files for " +
                    std::to_string(scenarios_.size()) + " scenarios");
        for (std::size_t k = 0; k < scenarios_.size(); ++k)
            for (std::size_t j = 0; j < k; ++j)
                require(scenarios_[j].name() != scenarios_[k].name(),
                        "scenarios " + scenarioFiles_[j] + " and " + scenarioFiles_[k] + " are both named '" +
                            scenarios_[k].name() + "'");
        require(!settings_.planners.empty(), "a bench needs at least one planner");
        for (std::size_t k = 0; k < settings_.planners.size(); ++k)
            require(std::find(settings_.planners.begin(), settings_.planners.begin() + static_cast<long>(k),
                              settings_.planners[k]) == settings_.planners.begin() + static_cast<long>(k),
                    "planner '" + settings_.planners[k] + "' is named twice");
        for (const auto &[planner, params] : settings_.params)
            require(std::find(settings_.planners.begin(), settings_.planners.end(), planner) !=
                        settings_.planners.end(),
                    "parameters are given for planner '" + planner + "', which is not in the bench");
        require(settings_.seeds >= 1, "seeds must be at least 1, got 0");
        require(settings_.seedOffset <= static_cast<unsigned long>(INT64_MAX) - settings_.seeds,
                "the seed offset " + std::to_string(settings_.seedOffset) + " is too large");
        require(std::isfinite(settings_.timeLimit) && settings_.timeLimit > 0.0,
                "the time limit must be finite and > 0, got " + formatNumber(settings_.timeLimit));
        require(std::isfinite(settings_.memoryLimitMb) && settings_.memoryLimitMb >= 0.0,
                "the memory limit must be finite and >= 0, got " + formatNumber(settings_.memoryLimitMb));
        require(std::isfinite(settings_.killAfter) &&
                    (settings_.killAfter == 0.0 || settings_.killAfter >= settings_.timeLimit),
                "the kill deadline must be 0 or at least the time limit, got " + formatNumber(settings_.killAfter));
        for (const Scenario &scenario : scenarios_)
        {
            const ScenarioSetup setup(scenario);
            for (const std::string &planner : settings_.planners)
            {
                const auto params = settings_.params.find(planner);
                configs_.push_back(makePlannerConfig(setup, PlannerRegistry::builtIn().find(planner),
                                                     params == settings_.params.end()
                                                         ? std::vector<std::pair<std::string, std::string>>{}
                                                         : params->second));
            }
        }
    }

    std::vector<RunSpec> BenchMatrix::specs() const
    {
        std::vector<RunSpec> specs;
        specs.reserve(scenarios_.size() * settings_.planners.size() * settings_.seeds);
        for (std::size_t k = 0; k < scenarios_.size(); ++k)
            for (const std::string &planner : settings_.planners)
                for (unsigned long seed = 1; seed <= settings_.seeds; ++seed)
                {
                    RunSpec spec;
                    spec.scenario = scenarios_[k].name();
                    spec.scenarioFile = scenarioFiles_[k];
                    spec.obstacleCount = scenarios_[k].obstacles().size();
                    spec.dynamic = scenarios_[k].hasMovingObstacles();
                    spec.planner = planner;
                    spec.seed = settings_.seedOffset + seed;
                    spec.timeLimit = settings_.timeLimit;
                    const auto params = settings_.params.find(planner);
                    if (params != settings_.params.end())
                        spec.params = params->second;
                    spec.iterations = settings_.iterations;
                    specs.push_back(std::move(spec));
                }
        return specs;
    }

    std::size_t BenchMatrix::mostPairs() const
    {
        std::size_t pairs = 0;
        for (const Scenario &s : scenarios_)
            pairs = std::max(pairs, s.pairs().size());
        return pairs;
    }

    double BenchMatrix::killDeadline() const
    {
        return settings_.killAfter > 0.0 ? settings_.killAfter : 2.0 * settings_.timeLimit + 30.0;
    }

    std::string BenchMatrix::setupText(const std::string &command, const std::vector<std::size_t> &which) const
    {
        const BenchMatrixSettings &a = settings_;
        std::ostringstream out;
        out << "twinmcs " << version() << " bench: every planner on every scenario with seeds " << a.seedOffset + 1
            << ".." << a.seedOffset + a.seeds
            << ", each run a child process 'twinmcs plan' (planning_time is its 'time').\n";
        out << "Command: " << command << "\n";
        out << "Scenarios:\n";
        for (const std::size_t k : which)
        {
            const Scenario &s = scenarios_.at(k);
            out << "  " << s.name() << " (" << scenarioFiles_[k] << "): " << s.obstacles().size() << " obstacles, "
                << s.pairs().size() << " pair(s), " << (s.hasMovingObstacles() ? "dynamic" : "static") << "\n";
        }
        out << "Time limit " << a.timeLimit << " s per run; a run still going after " << killDeadline()
            << " s is killed and counted as a timeout. Memory limit: "
            << (a.memoryLimitMb > 0.0 ? numberText(a.memoryLimitMb) + " MB address space (RLIMIT_AS)" : "none")
            << ".\n";
        if (a.iterations > 0)
            out << "Iteration budget: " << a.iterations << " per run (--iterations).\n";
        out << "Run properties: time = planning_time (s), wall time = the child process (s), memory = its peak "
               "resident memory (MB); status: error = ABORT, crash = CRASH; solution length = sum over the pairs "
               "of path_length (px); correct solution = accepted by the independent PlanValidator; time to "
               "first exact and final time = the plan's first_exact_time and final_time (s, exact plans); "
               "pair k ... = the plan's metrics of the k-th pair of the scenario (performance = Eq. 16: 3 steps "
               "+ 2 turns + path); fitness evaluations = the plan's fitness_evaluations, for the planners that "
               "count them.\n";
        return out.str();
    }
}  // namespace twinmcs
