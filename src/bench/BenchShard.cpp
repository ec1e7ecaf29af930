// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchShard.h>

#include <twinmcs/planners/PlannerRegistry.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <numeric>

namespace twinmcs
{
    namespace
    {
        // A planner that is not anytime is expected to stop at its first solution, on average this part of its limit.
        constexpr double kFirstSolutionShare = 0.25;
    }  // namespace

    BenchShard::BenchShard(std::size_t index, std::size_t count) : index_(index), count_(count)
    {
        if (count_ < 1 || index_ < 1 || index_ > count_)
            throw ompl::Exception("BenchShard", "a shard is K/N with 1 <= K <= N, got " + std::to_string(index) + "/" +
                                                    std::to_string(count));
    }

    BenchShard BenchShard::parse(const std::string &text)
    {
        const auto slash = text.find('/');
        const auto digits = [](const std::string &s) {
            return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
        };
        const std::string k = slash == std::string::npos ? "" : text.substr(0, slash);
        const std::string n = slash == std::string::npos ? "" : text.substr(slash + 1);
        if (!digits(k) || !digits(n) || std::stoul(k) < 1 || std::stoul(k) > std::stoul(n))
            throw ompl::Exception("BenchShard", "a shard is K/N with 1 <= K <= N (e.g. 2/4), got '" + text + "'");
        return BenchShard(std::stoul(k), std::stoul(n));
    }

    std::string BenchShard::text() const
    {
        return std::to_string(index_) + "/" + std::to_string(count_);
    }

    double BenchShard::expectedCost(const RunSpec &spec)
    {
        const bool anytime = PlannerRegistry::builtIn().find(spec.planner).optimizing;
        return anytime ? spec.timeLimit : kFirstSolutionShare * spec.timeLimit;
    }

    std::vector<std::size_t> BenchShard::assign(const std::vector<RunSpec> &matrix) const
    {
        std::vector<double> cost(matrix.size());
        for (std::size_t i = 0; i < matrix.size(); ++i)
            cost[i] = expectedCost(matrix[i]);
        std::vector<std::size_t> order(matrix.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
        std::vector<double> load(count_, 0.0);
        std::vector<std::size_t> part(matrix.size());
        for (const std::size_t i : order)
        {
            const auto lightest = std::min_element(load.begin(), load.end());
            load[static_cast<std::size_t>(lightest - load.begin())] += cost[i];
            part[i] = static_cast<std::size_t>(lightest - load.begin()) + 1;
        }
        return part;
    }

    std::vector<RunSpec> BenchShard::select(const std::vector<RunSpec> &matrix) const
    {
        const std::vector<std::size_t> part = assign(matrix);
        std::vector<RunSpec> mine;
        for (std::size_t i = 0; i < matrix.size(); ++i)
            if (part[i] == index_)
                mine.push_back(matrix[i]);
        return mine;
    }
}  // namespace twinmcs
