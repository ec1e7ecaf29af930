// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: the framework's parameters (declared with their ranges) and progress properties, and their
// validating setters.
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/planners/StepRecovery.h>

#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <thread>

namespace twinmcs
{
    void StepwisePlanner::declareFramework()
    {
        guideThreads_ = std::max(1u, std::thread::hardware_concurrency());
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = anytime_;
        specs_.directed = true;
        specs_.multithreaded = guideThreads_ > 1;
        specs_.canReportIntermediateSolutions = anytime_;

        declareParam<double>("step_size", this, &StepwisePlanner::setStepSize, &StepwisePlanner::getStepSize,
                             "0.1:0.1:1000.");
        declareParam<unsigned int>("max_stalls", this, &StepwisePlanner::setMaxStalls, &StepwisePlanner::getMaxStalls,
                                   "1:1:1000");
        declareParam<unsigned int>("max_steps", this, &StepwisePlanner::setMaxSteps, &StepwisePlanner::getMaxSteps,
                                   "1:1:100000");
        declareParam<bool>("project_separation", this, &StepwisePlanner::setProjectSeparation,
                           &StepwisePlanner::getProjectSeparation, "0,1");
        declareParam<bool>("full_step", this, &StepwisePlanner::setFullStep, &StepwisePlanner::getFullStep, "0,1");
        declareParam<std::string>("stepping", this, &StepwisePlanner::setStepping, &StepwisePlanner::getStepping,
                                  "joint,prioritised");
        declareParam<std::string>("habitat", this, &StepwisePlanner::setHabitat, &StepwisePlanner::getHabitat,
                                  "guide,goal,current");
        declareParam<std::string>("goal_term", this, &StepwisePlanner::setGoalTerm, &StepwisePlanner::getGoalTerm,
                                  "guide,straight");
        declareParam<std::string>("recovery", this, &StepwisePlanner::setRecovery, &StepwisePlanner::getRecovery,
                                  "guide,none");
        declareParam<unsigned int>("stuck_steps", this, &StepwisePlanner::setStuckSteps,
                                   &StepwisePlanner::getStuckSteps, "1:1:1000");
        declareParam<unsigned int>("recovery_steps", this, &StepwisePlanner::setRecoverySteps,
                                   &StepwisePlanner::getRecoverySteps, "1:1:1000");
        declareParam<unsigned int>("bridge_iterations", this, &StepwisePlanner::setBridgeIterations,
                                   &StepwisePlanner::getBridgeIterations, "0:1000:10000000");
        declareParam<bool>("anytime", this, &StepwisePlanner::setAnytime, &StepwisePlanner::getAnytime, "0,1");
        declareParam<unsigned int>("anytime_patience", this, &StepwisePlanner::setAnytimePatience,
                                   &StepwisePlanner::getAnytimePatience, "1:1:100");
        declareParam<bool>("anytime_partial", this, &StepwisePlanner::setAnytimePartial,
                           &StepwisePlanner::getAnytimePartial, "0,1");
        declareParam<unsigned int>("yield_cells", this, &StepwisePlanner::setYieldCells,
                                   &StepwisePlanner::getYieldCells, "0:1000:10000000");
        declareParam<double>("guide_resolution", this, &StepwisePlanner::setGuideResolution,
                             &StepwisePlanner::getGuideResolution, "0.:0.5:100.");
        declareParam<unsigned int>("guide_headings", this, &StepwisePlanner::setGuideHeadings,
                                   &StepwisePlanner::getGuideHeadings, "4:4:360");
        declareParam<unsigned int>("guide_cells", this, &StepwisePlanner::setGuideCells,
                                   &StepwisePlanner::getGuideCells, "1000:1000:100000000");
        declareParam<unsigned int>("guide_coarse_cells", this, &StepwisePlanner::setGuideCoarseCells,
                                   &StepwisePlanner::getGuideCoarseCells, "0:1024:100000000");
        declareParam<unsigned int>("guide_threads", this, &StepwisePlanner::setGuideThreads,
                                   &StepwisePlanner::getGuideThreads, "1:1:64");
        declareParam<unsigned int>("evaluations_per_step", this, &StepwisePlanner::setEvaluationsPerStep,
                                   &StepwisePlanner::getEvaluationsPerStep, "0:1:1000000");
        declareParam<unsigned int>("step_patience", this, &StepwisePlanner::setStepPatience,
                                   &StepwisePlanner::getStepPatience, "0:1:1000000");
        declareParam<bool>("skip_unchanged", this, &StepwisePlanner::setSkipUnchanged,
                           &StepwisePlanner::getSkipUnchanged, "0,1");
        declareParam<std::string>("reading", this, &StepwisePlanner::setReading, &StepwisePlanner::getReading,
                                  "paper,guided");
        declareParam<unsigned int>("candidate_samples", this, &StepwisePlanner::setCandidateSamples,
                                   &StepwisePlanner::getCandidateSamples, "0:1:1000");
        declareParam<double>("goal_weight", this, &StepwisePlanner::setGoalWeight, &StepwisePlanner::getGoalWeight,
                             "0.:0.1:10.");
        declareParam<double>("stick_weight", this, &StepwisePlanner::setStickWeight, &StepwisePlanner::getStickWeight,
                             "0.:0.1:10.");
        declareParam<double>("obstacle_weight", this, &StepwisePlanner::setObstacleWeight,
                             &StepwisePlanner::getObstacleWeight, "0.:0.1:10.");
        declareParam<double>("clearance_threshold", this, &StepwisePlanner::setClearanceThreshold,
                             &StepwisePlanner::getClearanceThreshold, "0.1:0.1:100.");
        declareParam<double>("smooth_weight", this, &StepwisePlanner::setSmoothWeight,
                             &StepwisePlanner::getSmoothWeight, "0.:0.1:10.");
        declareParam<double>("collision_penalty", this, &StepwisePlanner::setCollisionPenalty,
                             &StepwisePlanner::getCollisionPenalty, "1.:1.:1e9");

        addPlannerProgressProperty("steps INTEGER", [this] { return std::to_string(steps_.load()); });
        addPlannerProgressProperty("fitness evaluations INTEGER",
                                   [this] { return std::to_string(evaluations_.load()); });
        addPlannerProgressProperty("fitness evaluations per step REAL", [this] {
            const unsigned long steps = steps_.load();
            return std::to_string(steps == 0 ? 0.0 : static_cast<double>(evaluations_.load()) / steps);
        });
        addPlannerProgressProperty("stalls INTEGER", [this] { return std::to_string(stalls_.load()); });
        addPlannerProgressProperty("best distance to goal REAL",
                                   [this] { return std::to_string(bestDistance_.load()); });
        addPlannerProgressProperty("recoveries INTEGER", [this] { return std::to_string(recoveries_.load()); });
        addPlannerProgressProperty("bridges INTEGER", [this] { return std::to_string(bridges_.load()); });
        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.load()); });
        addPlannerProgressProperty("improvements INTEGER", [this] { return std::to_string(improvements_.load()); });
        addPlannerProgressProperty("yields INTEGER", [this] { return std::to_string(yields_.load()); });
        addPlannerProgressProperty("guide time REAL", [this] { return std::to_string(guideSeconds_.load()); });
        addPlannerProgressProperty("guide memory bytes INTEGER",
                                   [this] { return std::to_string(guideBytes_.load()); });
        addPlannerProgressProperty("guide refinements INTEGER",
                                   [this] { return std::to_string(refinements_.load()); });
    }

    StepwisePlanner::~StepwisePlanner()
    {
        freeMemory();
    }

    void StepwisePlanner::setAnytime(bool anytime)
    {
        anytime_ = anytime;
        specs_.optimizingPaths = anytime;
        specs_.canReportIntermediateSolutions = anytime;
    }

    void StepwisePlanner::setAnytimePatience(unsigned int rounds)
    {
        if (rounds < 1)
            throw ompl::Exception(getName(), "anytime_patience must be >= 1, got " + std::to_string(rounds));
        anytimePatience_ = rounds;
    }

    void StepwisePlanner::setStepSize(double step)
    {
        if (!std::isfinite(step) || step <= 0.0)
            throw ompl::Exception(getName(), "step_size must be finite and > 0, got " + std::to_string(step));
        settings_.stepSize = step;
    }

    void StepwisePlanner::setMaxStalls(unsigned int stalls)
    {
        if (stalls < 1)
            throw ompl::Exception(getName(), "max_stalls must be >= 1, got " + std::to_string(stalls));
        maxStalls_ = stalls;
    }

    void StepwisePlanner::setMaxSteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "max_steps must be >= 1, got " + std::to_string(steps));
        maxSteps_ = steps;
    }

    void StepwisePlanner::setHabitat(const std::string &habitat)
    {
        if (habitat != "guide" && habitat != "goal" && habitat != "current")
            throw ompl::Exception(getName(), "habitat must be guide, goal or current, got '" + habitat + "'");
        settings_.guideHabitat = habitat == "guide";
        settings_.goalHabitat = habitat != "current";
    }

    void StepwisePlanner::setGoalTerm(const std::string &term)
    {
        if (term != "guide" && term != "straight")
            throw ompl::Exception(getName(), "goal_term must be guide or straight, got '" + term + "'");
        settings_.guidedGoal = term == "guide";
    }

    void StepwisePlanner::setRecovery(const std::string &recovery)
    {
        if (recovery != "guide" && recovery != "none")
            throw ompl::Exception(getName(), "recovery must be guide or none, got '" + recovery + "'");
        settings_.recover = recovery == "guide";
    }

    void StepwisePlanner::setStuckSteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "stuck_steps must be >= 1, got " + std::to_string(steps));
        stuckSteps_ = steps;
    }

    void StepwisePlanner::setRecoverySteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "recovery_steps must be >= 1, got " + std::to_string(steps));
        recoverySteps_ = steps;
    }

    void StepwisePlanner::setGuideResolution(double resolution)
    {
        if (!std::isfinite(resolution) || resolution < 0.0)
            throw ompl::Exception(getName(), "guide_resolution must be finite and >= 0 px, got " + std::to_string(resolution));
        guideOptions_ = PairGuideOptions(resolution, guideOptions_.headings(), guideOptions_.maxCells());
    }

    void StepwisePlanner::setGuideHeadings(unsigned int headings)
    {
        if (headings < 4 || headings % 4 != 0)
            throw ompl::Exception(getName(), "guide_headings must be a multiple of 4 and >= 4, got " +
                                                 std::to_string(headings));
        guideOptions_ = PairGuideOptions(guideOptions_.resolution(), headings, guideOptions_.maxCells());
    }

    void StepwisePlanner::setGuideCells(unsigned int cells)
    {
        if (cells < 1000)
            throw ompl::Exception(getName(), "guide_cells must be >= 1000, got " + std::to_string(cells));
        guideOptions_ = PairGuideOptions(guideOptions_.resolution(), guideOptions_.headings(), cells);
    }

    void StepwisePlanner::setGuideCoarseCells(unsigned int cells)
    {
        if (cells != 0 && cells < 1000)
            throw ompl::Exception(getName(), "guide_coarse_cells must be 0 or >= 1000, got " + std::to_string(cells));
        guideCoarseCells_ = cells;
    }

    void StepwisePlanner::setGuideThreads(unsigned int threads)
    {
        if (threads < 1)
            throw ompl::Exception(getName(), "guide_threads must be >= 1, got " + std::to_string(threads));
        guideThreads_ = threads;
        specs_.multithreaded = threads > 1;
    }

    namespace
    {
        /** A parameter that distinguishes the two readings, with its value in each (as its getter formats it). */
        struct ReadingValue
        {
            const char *parameter;
            std::string paper;
            std::string guided;
        };

        /** The one table of the two readings: setReading() sets it, getReading() compares with it. */
        const std::vector<ReadingValue> &readingTable()
        {
            static const std::vector<ReadingValue> table{
                {"goal_term", "straight", "guide"},
                {"habitat", "goal", "guide"},
                {"recovery", "none", "guide"},
                {"anytime", "0", "1"},
                {"step_patience", "0", std::to_string(StepwisePlanner::kDefaultStepPatience)},
                {"skip_unchanged", "0", "1"},
                {"evaluations_per_step", "0", std::to_string(StepwisePlanner::kDefaultEvaluationsPerStep)},
                {"smooth_weight", ompl::toString(0.0), ompl::toString(StepwisePlanner::kDefaultSmoothWeight)},
            };
            return table;
        }
    }  // namespace

    void StepwisePlanner::setReading(const std::string &reading)
    {
        if (reading != "paper" && reading != "guided")
            throw ompl::Exception(getName(), "reading must be paper or guided, got '" + reading + "'");
        for (const ReadingValue &row : readingTable())
            params().setParam(row.parameter, reading == "paper" ? row.paper : row.guided);
    }

    std::string StepwisePlanner::getReading() const
    {
        bool paper = true, guided = true;
        for (const ReadingValue &row : readingTable())
        {
            const std::string value = params().getParams().at(row.parameter)->getValue();
            paper = paper && value == row.paper;
            guided = guided && value == row.guided;
        }
        return paper ? "paper" : guided ? "guided" : "custom";
    }

    void StepwisePlanner::setStepping(const std::string &stepping)
    {
        if (stepping != "joint" && stepping != "prioritised")
            throw ompl::Exception(getName(), "stepping must be joint or prioritised, got '" + stepping + "'");
        prioritised_ = stepping == "prioritised";
    }

}  // namespace twinmcs
