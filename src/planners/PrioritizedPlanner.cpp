// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/model/Version.h>
#include <twinmcs/planners/PrioritizedPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        // The distance from p to the segment [a, b], px.
        double segmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
        {
            const Vec2 ab = b - a;
            const double len2 = ab.squaredNorm();
            const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
            return (a + u * ab - p).norm();
        }

        std::vector<std::string> splitNames(const std::string &text)
        {
            std::vector<std::string> names;
            std::stringstream in(text);
            for (std::string item; std::getline(in, item, ',');)
            {
                const auto first = item.find_first_not_of(" \t");
                const auto last = item.find_last_not_of(" \t");
                names.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
            }
            return names;
        }

        // The seed of the plan of the pair at `position` of attempt `attempt`: a function of the request's seed.
        std::uint64_t pairSeed(std::uint64_t seed, unsigned int attempt, std::size_t position)
        {
            std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (1 + attempt * 64ULL + position);
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            return z ^ (z >> 31);
        }
    }  // namespace

    PrioritizedPlanner::PrioritizedPlanner(const ompl::base::SpaceInformationPtr &si, PlannerInfo inner)
      : ompl::base::Planner(si, "Prioritized:" + inner.name), inner_(std::move(inner))
    {
        if (!inner_.dynamic)
            throw ompl::Exception("PrioritizedPlanner", "planner '" + inner_.name +
                                                            "' does not support moving obstacles; prioritised "
                                                            "planning needs one that does");
        specs_.approximateSolutions = true;
        specs_.multithreaded = false;
        declareParam<std::string>("order", this, &PrioritizedPlanner::setOrder, &PrioritizedPlanner::getOrder,
                                  "auto,given,(every pair name once, comma-separated)");
        declareParam<unsigned int>("max_reorders", this, &PrioritizedPlanner::setMaxReorders,
                                   &PrioritizedPlanner::getMaxReorders, "0:1:1000");
        declareParam<bool>("avoid_starts", this, &PrioritizedPlanner::setAvoidStarts,
                           &PrioritizedPlanner::getAvoidStarts, "0,1");
        declareParam<bool>("optimize_pairs", this, &PrioritizedPlanner::setOptimizePairs,
                           &PrioritizedPlanner::getOptimizePairs, "0,1");
        forwardInnerParameters();
        addPlannerProgressProperty("attempts INTEGER", [this] { return std::to_string(attempts_); });
        addPlannerProgressProperty("pairs planned INTEGER", [this] { return std::to_string(pairsPlanned_); });
    }

    PrioritizedPlanner::~PrioritizedPlanner() = default;

    void PrioritizedPlanner::forwardInnerParameters()
    {
        probe_ = inner_.make(si_);
        for (const auto &[name, param] : probe_->params().getParams())
        {
            if (params().hasParam(name))
                continue;
            const std::string key = name;
            params().declareParam<std::string>(
                key,
                [this, key](const std::string &value) {
                    if (!probe_->params().setParam(key, value))
                        throw ompl::Exception(key + " = " + value + " refused: by planner '" + inner_.name + "'");
                    const auto same = [&](const auto &kv) { return kv.first == key; };
                    innerParams_.erase(std::remove_if(innerParams_.begin(), innerParams_.end(), same), innerParams_.end());
                    innerParams_.emplace_back(key, value);
                },
                [this, key] { return probe_->params().getParam(key)->getValue(); });
            params().getParam(key)->setRangeSuggestion(param->getRangeSuggestion());
        }
    }

    void PrioritizedPlanner::setOrder(const std::string &order)
    {
        const auto first = order.find_first_not_of(" \t");
        if (first == std::string::npos)
            throw ompl::Exception("PrioritizedPlanner", "order must be auto, given or pair names, got an empty text");
        order_ = order;
    }

    void PrioritizedPlanner::setMaxReorders(unsigned int reorders)
    {
        maxReorders_ = reorders;
    }

    void PrioritizedPlanner::setScenario(const Scenario &scenario, const PlanRequest &request,
                                         const PlannerRegistry &registry)
    {
        scenario_.emplace(scenario);
        request_ = request;
        registry_ = &registry;
    }

    void PrioritizedPlanner::clear()
    {
        Planner::clear();
        plan_ = Plan{};
        lastOrder_.clear();
        attempts_ = 0;
        pairsPlanned_ = 0;
    }

    void PrioritizedPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (pdef_ == nullptr)
            return;
        for (unsigned int k = 0; k < pdef_->getStartStateCount(); ++k)
            data.addStartVertex(ompl::base::PlannerDataVertex(pdef_->getStartState(k)));
    }

    std::vector<std::size_t> PrioritizedPlanner::heuristicOrder(const Scenario &scenario)
    {
        const auto &pairs = scenario.pairs();
        const std::size_t n = pairs.size();
        const double reach = 0.5 * (scenario.stick().length() + scenario.stick().tolerance()) + scenario.robot().radius() +
                             0.5 * scenario.stick().width();
        std::vector<double> route(n);
        std::vector<int> score(n, 0);
        for (std::size_t k = 0; k < n; ++k)
        {
            const Vec2 start = PairPose::fromPlacement(pairs[k].start()).center;
            const Vec2 goal = PairPose::fromPlacement(pairs[k].goal()).center;
            route[k] = (goal - start).norm();
            for (std::size_t m = 0; m < n; ++m)
            {
                if (m == k)
                    continue;
                const Vec2 a = PairPose::fromPlacement(pairs[m].start()).center;
                const Vec2 b = PairPose::fromPlacement(pairs[m].goal()).center;
                // k's goal on m's straight route: k should come after m (+1); k's start on it: before (-1).
                if (segmentDistance(goal, a, b) < 2.0 * reach)
                    ++score[k];
                if (segmentDistance(start, a, b) < 2.0 * reach)
                    --score[k];
            }
        }
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return score[a] != score[b] ? score[a] < score[b] : route[a] > route[b];
        });
        return order;
    }

    std::vector<std::size_t> PrioritizedPlanner::initialOrder(const Scenario &scenario) const
    {
        const std::size_t n = scenario.pairs().size();
        if (order_ == "auto")
            return heuristicOrder(scenario);
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        if (order_ == "given")
            return order;
        const std::vector<std::string> names = splitNames(order_);
        order.clear();
        for (const std::string &name : names)
        {
            const auto it = std::find_if(scenario.pairs().begin(), scenario.pairs().end(),
                                         [&](const PairSpec &p) { return p.name() == name; });
            if (it == scenario.pairs().end())
                throw ompl::Exception("PrioritizedPlanner", "order names pair '" + name + "', which scenario '" +
                                                                scenario.name() + "' does not have");
            const auto k = static_cast<std::size_t>(it - scenario.pairs().begin());
            if (std::find(order.begin(), order.end(), k) != order.end())
                throw ompl::Exception("PrioritizedPlanner", "order names pair '" + name + "' twice");
            order.push_back(k);
        }
        if (order.size() != n)
            throw ompl::Exception("PrioritizedPlanner", "order must name all " + std::to_string(n) +
                                                            " pairs of scenario '" + scenario.name() + "', got " +
                                                            std::to_string(order.size()));
        return order;
    }

    std::size_t PrioritizedPlanner::planInOrder(const std::vector<std::size_t> &order,
                                                const ompl::base::PlannerTerminationCondition &ptc,
                                                std::vector<std::optional<PlanPair>> &planned, Plan &failure)
    {
        const Scenario &scenario = *scenario_;
        const std::size_t n = order.size();
        planned.assign(n, std::nullopt);
        const double margin = PairValidityChecker::kDefaultSafetyMargin;
        const PairGeometry geometry(scenario.robot().radius(), scenario.stick().width());
        for (std::size_t position = 0; position < n; ++position)
        {
            const std::size_t k = order[position];
            std::vector<PairTrajectory> others;
            for (std::size_t q = 0; q < n; ++q)
            {
                const std::size_t m = order[q];
                if (q < position)
                    others.emplace_back(planned[m]->waypoints);
                else if (q > position && avoidStarts_)
                {
                    const PairPlacement &s = scenario.pairs()[m].start();
                    others.emplace_back(std::vector<Waypoint>{{0.0, s.i.x(), s.i.y(), s.j.x(), s.j.y()}});
                }
            }
            const Scenario single(scenario.name(), scenario.bounds(), scenario.robot(), scenario.stick(),
                                  scenario.goalTolerance(), scenario.obstacles(), {scenario.pairs()[k]});
            PlanRequest request;
            request.planner = inner_.name;
            request.seed = pairSeed(request_.seed, attempts_, position);
            request.simplify = request_.simplify;
            request.params = innerParams_;
            // Every pair still to plan gets an equal share of the time left, and one share is kept for a
            // re-ordering: a pair that cannot be planned in this order does not take all the time.
            const double left = request_.timeLimit - ompl::time::seconds(ompl::time::now() - started_);
            request.timeLimit = std::max(left, 1e-3) / static_cast<double>(n - position + 1);
            PlanSurroundings surroundings;
            surroundings.movingPairs = others;
            surroundings.stop = [&ptc] { return ptc(); };
            surroundings.firstSolution = !optimizePairs_;
            surroundings.spaceTime = true;
            Plan sub = planScenario(single, request, *registry_, surroundings);
            OMPL_INFORM("%s: attempt %u, pair '%s' (%zu of %zu): %s in %.3f s of %.3f s", getName().c_str(), attempts_ + 1,
                        scenario.pairs()[k].name().c_str(), position + 1, n, toString(sub.status), sub.planningTime,
                        request.timeLimit);
            bool parked = sub.status == PlanStatus::Exact && sub.pairs.size() == 1;
            if (parked)
            {
                // The pair parks where it ends, for ever: no earlier pair may pass there afterwards.
                const CollisionWorld movers(scenario.bounds(), {}, geometry, others);
                const PairTrajectory mine(sub.pairs[0].waypoints);
                parked = movers.movingPairsClearFrom(mine.poseAt(mine.endTime()), margin) <= mine.endTime();
                if (!parked)
                    sub.message = "pair '" + scenario.pairs()[k].name() + "' would be run over at its goal";
            }
            if (!parked)
            {
                failure = sub;
                if (failure.message.empty())
                    failure.message = "pair '" + scenario.pairs()[k].name() + "': " + toString(sub.status);
                return position;
            }
            planned[k] = sub.pairs[0];
            for (const auto &[name, figures] : sub.metrics)
                failure.metrics[name] = figures;
            pairsPlanned_ = static_cast<unsigned int>(position + 1);
        }
        return n;
    }

    ompl::base::PlannerStatus PrioritizedPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!scenario_ || registry_ == nullptr)
        {
            OMPL_ERROR("%s: needs setScenario() before solve()", getName().c_str());
            return ompl::base::PlannerStatus::ABORT;
        }
        checkValidity();
        const Scenario &scenario = *scenario_;
        const std::size_t n = scenario.pairs().size();
        started_ = ompl::time::now();
        std::vector<std::size_t> order = initialOrder(scenario);
        std::set<std::vector<std::size_t>> tried;
        ompl::RNG rng(static_cast<std::uint_fast32_t>(pairSeed(request_.seed, 0, n) | 1U));
        attempts_ = 0;
        std::vector<std::optional<PlanPair>> best;
        std::size_t bestCount = 0;
        std::map<std::string, std::map<std::string, double>> bestMetrics;
        std::string why;
        bool exact = false;
        PlanStatus lastStatus = PlanStatus::Timeout;
        while (!ptc())
        {
            tried.insert(order);
            lastOrder_ = order;
            std::vector<std::optional<PlanPair>> planned;
            Plan failure;
            const std::size_t done = planInOrder(order, ptc, planned, failure);
            ++attempts_;
            if (done >= bestCount)
            {
                best = planned;
                bestCount = done;
                bestMetrics = failure.metrics;
            }
            if (done == n)
            {
                exact = true;
                break;
            }
            why = failure.message;
            lastStatus = failure.status;
            if (attempts_ > maxReorders_)
                break;
            // The pair that failed goes first; an order tried before is replaced by a random one.
            const std::size_t failed = order[done];
            order.erase(order.begin() + static_cast<std::ptrdiff_t>(done));
            order.insert(order.begin(), failed);
            for (int shuffle = 0; tried.count(order) > 0 && shuffle < 100; ++shuffle)
                for (std::size_t q = n; q > 1; --q)
                    std::swap(order[q - 1], order[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(q) - 1))]);
        }

        plan_ = Plan{};
        plan_.version = version();
        plan_.scenario = scenario.name();
        plan_.planner = request_.planner;
        plan_.seed = request_.seed;
        const double elapsed = ompl::time::seconds(ompl::time::now() - started_);
        // Unplanned pairs stay at their starts, which every planned pair avoided (avoid_starts).
        const bool partial = !exact && bestCount > 0 && avoidStarts_;
        if (exact || partial)
        {
            for (std::size_t k = 0; k < n; ++k)
            {
                const PairSpec &spec = scenario.pairs()[k];
                if (best[k])
                    plan_.pairs.push_back(*best[k]);
                else
                    plan_.pairs.push_back({spec.name(), {{0.0, spec.start().i.x(), spec.start().i.y(),
                                                          spec.start().j.x(), spec.start().j.y()}}});
            }
            // The planned pairs keep their plans' figures (fitness evaluations, ...); the others get theirs here.
            ScenarioSetup::addMetrics(scenario, plan_);
            for (const auto &[pair, figures] : bestMetrics)
                for (const auto &[key, value] : figures)
                    plan_.metrics[pair].emplace(key, value);
            plan_.status = exact ? PlanStatus::Exact : PlanStatus::Approximate;
            if (exact)
                for (auto &[pair, figures] : plan_.metrics)
                    figures["first_exact_time"] = figures["final_time"] = elapsed;
            else
                plan_.message = std::to_string(bestCount) + " of " + std::to_string(n) + " pairs planned after " +
                                std::to_string(attempts_) + " orders; last failure: " + why;
        }
        else
        {
            plan_.status = ptc() || lastStatus == PlanStatus::Timeout ? PlanStatus::Timeout : PlanStatus::Error;
            plan_.message = "no order planned every pair in " + std::to_string(attempts_) + " attempts" +
                            (why.empty() ? "" : "; last failure: " + why);
        }
        if (exact)
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        return partial ? ompl::base::PlannerStatus::APPROXIMATE_SOLUTION : ompl::base::PlannerStatus::TIMEOUT;
    }
}  // namespace twinmcs
