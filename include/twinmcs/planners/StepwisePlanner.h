// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/guide/PairGuide.h>
#include <twinmcs/optimizers/StepOptimizer.h>
#include <twinmcs/planners/StepEncoding.h>
#include <twinmcs/planners/StepFitness.h>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    class PairEncoding;
    class StepRecovery;

    /**
     * The step-wise (local) planning scheme of the Konar group (Chakraborty, Konar et al., "Cooperative
     * multi-robot path planning using differential evolution", 2009) that B. Sahu, P. K. Das and
     * M. R. Kabat, "Multi-robot cooperation and path planning using modified cuckoo search", build on: the
     * path grows from the start one step at a time. Each step a per-step optimiser (a StepOptimizer: CS,
     * MCS, ...) chooses the next state inside the step window by minimising StepFitness; the motion
     * validator (si->checkMotion, certified on robot pairs) checks the move, and the pair(s) move.
     *
     * solve() is Algorithm 2 of the paper, a step at a time: the encoding (StepEncoding) sets the step's box
     * and initial habitat C around the current state, the optimiser searches it for the best next C' by the
     * fitness F (Eq. 12-14 with a goal term), a C' that decodes to a valid state along a certified motion is the
     * next state, and none is a wait. Two encodings: PairEncoding for robot pairs (a StickPairStateSpace or
     * MultiPairStateSpace whose checker is a PairValidityChecker, with a goal that can be sampled, e.g. a
     * GoalState; the next centres of both robots of every pair), RealVectorEncoding for any other space whose
     * states have real coordinates (copyToReals/copyFromReals).
     *
     * Several pairs move every step: by default jointly (one search over all their centres, one certified
     * check of the joint motion, which covers pair-pair clearance); stepping = prioritised searches the
     * pairs in order instead. Each search starts from the habitat (by default each robot's step straight
     * toward its goal).
     *
     * When the goal is within one step and the direct motion is valid it is taken (exact solution). A step
     * with no feasible candidate is a wait (it counts as a step). By default the search is guided
     * (docs/algorithms.md, "Beyond the paper"): each pair's goal term is its cost-to-go over the poses it can
     * take (PairGuide, built once per problem and shared through GuideCache) measured through a "carrot", the
     * farthest pose of the guide's path that a straight certified motion reaches; a stuck search (no new
     * least cost-to-go for stuck_steps steps, or max_stalls waits in a row) follows the guides for a stretch
     * (StepRecovery), pairs in one another's way make way (yield_cells), and where none of that helps a
     * certified RRT-Connect bridge joins it to the goal. In the
     * paper's reading (goal_term = straight, habitat = goal, recovery = none, anytime = false), after max_stalls consecutive
     * waits, after max_steps steps, or when the termination condition fires (also polled inside the
     * optimiser), the path to the state closest to the goal is returned as an approximate solution (TIMEOUT
     * if the planner never got closer than the start); so it is too when the recovery fails.
     *
     * Among moving obstacles (a SpaceTimePairStateSpace over the pairs, as ScenarioSetup builds for such
     * scenarios) every step also advances the time by step_size / max_speed (longer if the speed limit needs
     * it): candidates are judged against the obstacles where they will be at the end of the step, the motion
     * is certified over the step's duration with the obstacles moving, and a step with no feasible move is a
     * wait in place (kept in the path when that wait is itself valid), so plans carry the real times.
     *
     * All randomness comes from the planner's own generator (seeded by OMPL's global seed), so the same
     * seed gives the same path.
     */
    class StepwisePlanner : public ompl::base::Planner
    {
    public:
        /** evaluations_per_step's default. */
        static constexpr unsigned int kDefaultEvaluationsPerStep = 0;
        /** step_patience's default. */
        static constexpr unsigned int kDefaultStepPatience = 100;
        /** guide_coarse_cells' default. */
        static constexpr unsigned int kDefaultGuideCoarseCells = 65536;
        /** smooth_weight's default. */
        static constexpr double kDefaultSmoothWeight = 1.0;

        /**
         * @param si the space information; @param name the planner's name; @param optimizer the per-step
         *        optimiser.
         * @throws ompl::Exception if si or optimizer is null.
         */
        StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                        StepOptimizerPtr optimizer);
        ~StepwisePlanner() override;

        using ompl::base::Planner::solve;
        /** Algorithm 2, a step at a time (see the class comment), until the goal, giving up, or `ptc`. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** Forgets the last solve() (its path, statistics and recovery state) and reseeds the generator. */
        void clear() override;
        /** As ompl::base::Planner::setup(). */
        void setup() override;
        /** The search's path (tag 0, in order, edges between consecutive states), a sample of the candidates
         *  evaluated at each step (tag 1, an edge from the state the step started at) and, after an anytime
         *  improvement, the best path (tag 2, from the start; its end is the goal vertex). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /**
         * s_max: how far each robot (or, on a generic space, the state) moves in one step, px (state-space
         * distance on a generic space). @throws ompl::Exception naming step_size and the value unless finite
         * and > 0.
         */
        void setStepSize(double step);
        /** s_max; default 20 px. */
        double getStepSize() const { return settings_.stepSize; }

        /** Consecutive waits before giving up. @throws ompl::Exception naming max_stalls unless >= 1. */
        void setMaxStalls(unsigned int stalls);
        /** Default 10. */
        unsigned int getMaxStalls() const { return maxStalls_; }

        /** Steps (moves and waits) before giving up. @throws ompl::Exception naming max_steps unless >= 1. */
        void setMaxSteps(unsigned int steps);
        /** Default 1000. */
        unsigned int getMaxSteps() const { return maxSteps_; }

        /** True (default): project the proposed separation onto the stick tolerance; false: reject it. */
        void setProjectSeparation(bool project) { settings_.projectSeparation = project; }
        /** See setProjectSeparation(). */
        bool getProjectSeparation() const { return settings_.projectSeparation; }

        /** True (default): every step moves the fastest robot exactly step_size; false: at most step_size. */
        void setFullStep(bool full) { settings_.fullStep = full; }
        /** See setFullStep(). */
        bool getFullStep() const { return settings_.fullStep; }

        /**
         * The initial habitat of each step's search (Algorithm 2's input C, which the paper leaves open):
         * "guide" (default): the pose one step along the pair's guide (as "goal" where the pair has no guide);
         * "goal": every robot's step straight toward its goal (the greedy move, or the goal itself when within
         * a step); "current": the current centres (in full_step mode a no-move, infeasible).
         * @throws ompl::Exception naming habitat and the value for anything else.
         */
        void setHabitat(const std::string &habitat);
        /** See setHabitat(). */
        std::string getHabitat() const
        {
            return settings_.guideHabitat ? "guide" : settings_.goalHabitat ? "goal" : "current";
        }

        /**
         * Several pairs: "joint" (default): one search over all pairs' centres (4 numbers a pair), one certified
         * check of the joint motion; "prioritised": the pairs search in order, each with its own 4 numbers,
         * the earlier pairs at their chosen next poses (a pair whose chosen motion is refused searches again
         * with the motion checked for every candidate, as the joint step does), then the joint motion is checked
         * (twice the evaluations a step for two pairs). @throws ompl::Exception naming stepping and the value otherwise.
         */
        void setStepping(const std::string &stepping);
        /** See setStepping(). */
        std::string getStepping() const { return prioritised_ ? "prioritised" : "joint"; }

        /**
         * The per-step fitness-evaluation budget given to the optimiser (StepProblem::maxEvaluations): 0
         * (default) lets each optimiser run its own iteration budget; n > 0 makes every population method
         * (CS, MCS, ICFA, ABCO) spend exactly n evaluations on a step's search, so that they compare at equal
         * cost. Prioritised stepping shares n among the pairs that search. A search repeated with the motion
         * checked (after the chosen motion was refused) gets the budget again; the evaluations actually spent
         * are reported ("fitness evaluations per step").
         */
        void setEvaluationsPerStep(unsigned int evaluations) { evaluationsPerStep_ = evaluations; }
        /** See setEvaluationsPerStep(). */
        unsigned int getEvaluationsPerStep() const { return evaluationsPerStep_; }

        /**
         * Convergence of a step's search (StepProblem::patience): 0 is off (the paper's reading: the optimiser's
         * iteration budget, or evaluations_per_step); n > 0 also ends the search after n evaluations in a row
         * that find no better candidate than the best so far. Not used beside evaluations_per_step (a budget is
         * spent exactly). Default kDefaultStepPatience.
         */
        void setStepPatience(unsigned int evaluations) { stepPatience_ = evaluations; }
        /** See setStepPatience(). */
        unsigned int getStepPatience() const { return stepPatience_; }

        /**
         * True (default): an egg equal to its nest (a local walk in which no variable switched, about a tenth
         * of MCS's local walk with 8 variables) keeps its nest's fitness without being evaluated again; false is
         * the paper's reading, which counts those evaluations too. The path is the same either way unless an
         * evaluation budget or a patience is set (it then buys other evaluations).
         */
        void setSkipUnchanged(bool skip) { skipUnchanged_ = skip; }
        /** See setSkipUnchanged(). */
        bool getSkipUnchanged() const { return skipUnchanged_; }

        /**
         * Sets every parameter that distinguishes the two readings at once: "paper" is the reading of Sahu, Das
         * and Kabat that docs/results.md reproduces (goal_term = straight, habitat = goal, recovery = none,
         * anytime = 0, step_patience = 0, skip_unchanged = 0, evaluations_per_step = 0, smooth_weight = 0);
         * "guided" restores
         * the defaults of all of them. Parameters set after it override it.
         * @throws ompl::Exception naming reading and the value for anything else.
         */
        void setReading(const std::string &reading);
        /** "paper" or "guided" when those parameters are one reading's, "custom" otherwise. */
        std::string getReading() const;

        /**
         * The goal term of the fitness: "guide" (default): each pair's cost-to-go to its goal over the poses it
         * can take (PairGuide, a navigation function that knows the stick and the static obstacles);
         * "straight": the paper's straight-line distance of every robot to its goal. A pair the guide does not
         * reach, and a problem without robot pairs, use the straight term.
         * @throws ompl::Exception naming goal_term and the value for anything else.
         */
        void setGoalTerm(const std::string &term);
        /** See setGoalTerm(). */
        std::string getGoalTerm() const { return settings_.guidedGoal ? "guide" : "straight"; }

        /**
         * What a stuck search does: "guide" (default): after stuck_steps steps without a new least sum of
         * cost-to-go (or max_stalls waits in a row), the pairs follow their guides for recovery_steps steps
         * (twice as many each time it happens again), then the search resumes; where the guides cannot move
         * them, a certified RRT-Connect bridge of at most bridge_iterations iterations joins the current state
         * to the goal, and the run ends when that fails too (the bridge is deterministic: its budget
         * counts iterations). "none": the paper's: the run ends after
         * max_stalls waits in a row. @throws ompl::Exception naming recovery and the value otherwise.
         */
        void setRecovery(const std::string &recovery);
        /** See setRecovery(). */
        std::string getRecovery() const { return settings_.recover ? "guide" : "none"; }

        /** Steps without progress that make a search stuck. @throws ompl::Exception naming stuck_steps unless >= 1. */
        void setStuckSteps(unsigned int steps);
        /** Default 8. */
        unsigned int getStuckSteps() const { return stuckSteps_; }

        /** Steps of the first guide-following stretch. @throws ompl::Exception naming recovery_steps unless >= 1. */
        void setRecoverySteps(unsigned int steps);
        /** Default 10. */
        unsigned int getRecoverySteps() const { return recoverySteps_; }

        /**
         * RRT-Connect iterations a bridge may take (0: no bridge); a tenth of them where a pair's guide does not
         * reach it (the goal is then most likely sealed off). Default 100000.
         */
        void setBridgeIterations(unsigned int iterations) { bridgeIterations_ = iterations; }
        /** See setBridgeIterations(). */
        unsigned int getBridgeIterations() const { return bridgeIterations_; }

        /**
         * Several pairs (recovery = guide): when a search is stuck and the last guide-following stretch made no
         * progress, or a pair's guide is blocked by another pair, the pairs first try to make way for one
         * another (StepRecovery::yield: the farthest pair's guide path is its route, the pairs on it move to
         * the nearest lattice poses off it, then it goes to its goal), at most kYieldsPerPair times a pair in
         * a run. This is the most lattice cells each search for a place off the route settles; 0 turns
         * yielding off (then only the bridge parts pairs). Default 20000.
         */
        void setYieldCells(unsigned int cells) { yieldCells_ = cells; }
        /** See setYieldCells(). */
        unsigned int getYieldCells() const { return yieldCells_; }

        /**
         * Anytime improvement (default true; false is the paper's reading): after the first exact path, until the
         * termination condition fires, the problem's optimisation objective (path length without one) is
         * satisfied, or anytime_patience rounds in a row bring nothing better, the path is improved by certified
         * shortcutting and cut again into steps (PathImprover), and each better path is added to the problem
         * definition (and passed to its intermediate-solution callback). Not among moving obstacles.
         */
        void setAnytime(bool anytime);
        /** See setAnytime(). */
        bool getAnytime() const { return anytime_; }
        /** Rounds without a better path that end the improvement. @throws ompl::Exception naming anytime_patience unless >= 1. */
        void setAnytimePatience(unsigned int rounds);
        /** Default 3. */
        unsigned int getAnytimePatience() const { return anytimePatience_; }
        /**
         * True (default): the anytime rounds also make partial shortcuts, one pair's component at a time
         * (PathImprover::partialShortcut); false: whole-state shortcuts only.
         */
        void setAnytimePartial(bool partial) { anytimePartial_ = partial; }
        /** See setAnytimePartial(). */
        bool getAnytimePartial() const { return anytimePartial_; }

        /**
         * The guide's lattice spacing, px (0, the default: the finest that keeps guide_cells).
         * @throws ompl::Exception naming guide_resolution unless finite and >= 0.
         */
        void setGuideResolution(double resolution);
        /** See setGuideResolution(). */
        double getGuideResolution() const { return guideOptions_.resolution(); }
        /** The guide's heading bins. @throws ompl::Exception naming guide_headings unless a multiple of 4. Default 16. */
        void setGuideHeadings(unsigned int headings);
        /** See setGuideHeadings(). */
        unsigned int getGuideHeadings() const { return guideOptions_.headings(); }
        /**
         * The most lattice cells of one pair's guide (8 bytes each). @throws ompl::Exception naming guide_cells
         * unless >= 1000. Default 262144.
         */
        void setGuideCells(unsigned int cells);
        /** See setGuideCells(). */
        unsigned int getGuideCells() const { return static_cast<unsigned int>(guideOptions_.maxCells()); }

        /**
         * Coarse guides first: n > 0 (default kDefaultGuideCoarseCells) builds each pair's guide first on a lattice
         * of at most n cells (cheaper by about guide_cells / n) and plans with it when it reaches every pair from
         * the start; the guide_cells lattice is built at once where it does not, and (recovery = guide) when the
         * search first gets stuck, so that a recovery always follows the fine guides (docs/algorithms.md, "Coarse
         * guides first"). Progress property "guide refinements".
         * 0, or n >= guide_cells, or a set guide_resolution, or moving obstacles: the guide_cells lattice only.
         * @throws ompl::Exception naming guide_coarse_cells unless 0 or >= 1000.
         */
        void setGuideCoarseCells(unsigned int cells);
        /** See setGuideCoarseCells(). */
        unsigned int getGuideCoarseCells() const { return guideCoarseCells_; }

        /**
         * How many pairs' guides are built at once, in threads of their own (the guides do not depend on one
         * another; the same guides whatever the number). Default: the machine's hardware threads
         * (std::thread::hardware_concurrency), at least 1. @throws ompl::Exception naming guide_threads unless >= 1.
         */
        void setGuideThreads(unsigned int threads);
        /** See setGuideThreads(). */
        unsigned int getGuideThreads() const { return guideThreads_; }

        /** Candidates kept per step for getPlannerData() (0: none); default 8. */
        void setCandidateSamples(unsigned int samples) { candidateSamples_ = samples; }
        /** See setCandidateSamples(). */
        unsigned int getCandidateSamples() const { return candidateSamples_; }

        /** The fitness weights and thresholds (see StepFitness); the setters forward and validate. */
        void setGoalWeight(double w) { fitness_.setGoalWeight(w); }
        /** See setGoalWeight(). */
        double getGoalWeight() const { return fitness_.getGoalWeight(); }
        /** w1 (StepFitness::setStickWeight()). */
        void setStickWeight(double w) { fitness_.setStickWeight(w); }
        /** See setStickWeight(). */
        double getStickWeight() const { return fitness_.getStickWeight(); }
        /** w2 (StepFitness::setObstacleWeight()). */
        void setObstacleWeight(double w) { fitness_.setObstacleWeight(w); }
        /** See setObstacleWeight(). */
        double getObstacleWeight() const { return fitness_.getObstacleWeight(); }
        /** D_th, px (StepFitness::setClearanceThreshold()). */
        void setClearanceThreshold(double d) { fitness_.setClearanceThreshold(d); }
        /** See setClearanceThreshold(). */
        double getClearanceThreshold() const { return fitness_.getClearanceThreshold(); }
        /** The collision penalty (StepFitness::setCollisionPenalty()). */
        void setCollisionPenalty(double p) { fitness_.setCollisionPenalty(p); }
        /** w_s (StepFitness::smoothPart; robot pairs only); default kDefaultSmoothWeight, 0 in the paper's reading. */
        void setSmoothWeight(double w) { fitness_.setSmoothWeight(w); }
        /** See setSmoothWeight(). */
        double getSmoothWeight() const { return fitness_.getSmoothWeight(); }
        /** See setCollisionPenalty(). */
        double getCollisionPenalty() const { return fitness_.getCollisionPenalty(); }
        /** The fitness these weights and thresholds configure. */
        const StepFitness &fitness() const { return fitness_; }

        /** The per-step optimiser (null for a planner with a deterministic step rule). */
        const StepOptimizerPtr &getOptimizer() const { return optimizer_; }

        ///@{
        /** Statistics of the last solve(): steps (moves and waits), fitness evaluations, waits. */
        unsigned long getStepCount() const { return steps_; }
        unsigned long getEvaluationCount() const { return evaluations_; }
        unsigned long getStallCount() const { return stalls_; }
        ///@}
        /** The smallest distance to the goal reached by the last solve() (goal's distance measure). */
        double getBestGoalDistance() const { return bestDistance_; }
        ///@{
        /** Guide-following stretches and RRT-Connect bridges of the last solve(). */
        unsigned long getRecoveryCount() const { return recoveries_; }
        unsigned long getBridgeCount() const { return bridges_; }
        ///@}
        /** Better paths the anytime improvement found in the last solve(). */
        unsigned long getImprovementCount() const { return improvements_; }
        /** The cost of the best exact path of the last solve() under its objective (infinity before one). */
        double getBestCost() const { return bestCost_; }
        /** Times pairs made way for one another (yield) in the last solve(). */
        unsigned long getYieldCount() const { return yields_; }
        /** Time the last solve() spent obtaining its guides (building, or finding them cached), s. */
        double getGuideSeconds() const { return guideSeconds_; }
        /** Memory of the last solve()'s guides (coarse and fine), bytes. */
        unsigned long getGuideBytes() const { return guideBytes_; }
        /** 1 if the last solve() replaced coarse guides by the fine ones (guide_coarse_cells), else 0. */
        unsigned long getGuideRefinements() const { return refinements_; }

    protected:
        /**
         * For a planner whose steps follow a deterministic rule instead of a per-step optimiser (SDA): no
         * optimiser; the derived class overrides takeStep() and requiresPairs().
         * @param si the space information; @param name the planner's name.
         * @param rule a short name of the rule for the log, e.g. "shortest distance".
         * @throws ompl::Exception if si is null.
         */
        StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, const char *rule);

        /**
         * Called at the start of every solve(), before the first step: a derived planner passes parameters
         * that depend on the framework's (e.g. the step size) to its optimiser. Default: nothing.
         */
        virtual void configureOptimizer() {}

        /**
         * One step from `current` (not within one step of the goal) into `next`. `problem` holds the step's
         * box and habitat; pairs()->arrived() tells which pairs are within one step of their goals. Default: the
         * per-step optimiser's search (joint or prioritised). The termination condition must be polled in any
         * long loop. @return true if the state moved to a valid `next` along a valid motion, false for a wait.
         */
        virtual bool takeStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                              const ompl::base::PlannerTerminationCondition &ptc);

        /** True if the planner only works on robot pairs (solve() aborts on other problems). Default false. */
        virtual bool requiresPairs() const { return false; }

        /**
         * The robot-pair encoding of the problem being solved (null on a generic space): its view, checker, goal
         * poses, which pairs go straight to their goals this step, the pair moves, the time a step takes and the
         * guided goal distance.
         */
        const PairEncoding *pairs() const { return pairs_; }
        /** Adds `count` to the fitness-evaluation statistics (a derived rule's candidate evaluations). */
        void countEvaluations(unsigned long count) { evaluations_ += count; }

    private:
        /**
         * Reads the problem from `start`: a goal state if the goal can give one, and the encoding (robot pairs or
         * real coordinates). @return false if there is no encoding (no real coordinates to optimise).
         */
        bool prepare(const ompl::base::State *start);
        /** The loop state of one solve() (StepwisePlanner.cpp). */
        struct Run;
        /**
         * The fitness of decision x from the run's current state (the encoding's), decoded into its scratch
         * state; a sample of the candidates is kept for getPlannerData().
         */
        double evaluate(Run &run, const std::vector<double> &x);
        /** The step from the run's current state into `next`: a search, or a step along the guides. */
        bool stepOnce(Run &run, StepProblem &problem, ompl::base::State *next,
                      const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * After a stuck search (recovery = guide): pairs make way for one another, or follow their guides for a
         * stretch, or a bridge joins the goal. @return false when the run must end.
         */
        bool recoverIfStuck(Run &run, bool stuck, bool guideFailed, const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * The goal, when it is within one step of the run's current state and the motion there is valid (its
         * time set among moving obstacles): appended to the path. @return true if the goal was reached so.
         */
        bool arrive(Run &run);
        /** Notes the path's last state: the goal reached, or the nearest to it yet. */
        void noteLast(Run &run);
        /**
         * Fills the box and initial decision (the habitat) of a step from `current` (the encoding), and the
         * search's budget, patience and unchanged-egg rule.
         */
        void makeBox(const ompl::base::State *current, StepProblem &problem);
        /**
         * One search of `problem` decoded into `next`; when the chosen state is valid but the motion to it is
         * refused, a second search with the motion checked for every candidate. @return true if `next` is
         * reached from `current` by a valid motion.
         */
        bool searchWithMotion(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                              const ompl::base::PlannerTerminationCondition &ptc);
        /** One prioritised step of all pairs into `next`; false if the joint motion is not valid (a wait). */
        bool prioritisedStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                             const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * Obtains each pair's guide (PairEncoding::buildGuides) and sets up the recovery.
         * @return false if `ptc` stopped a build (then there are no guides).
         */
        bool prepareGuides(const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * Builds the guides on `lattice` (timed and measured into the guide statistics) and hands them to the
         * recovery. @return false if `ptc` stopped the build.
         */
        bool buildGuides(const PairGuideOptions &lattice, const ompl::base::PlannerTerminationCondition &ptc);
        /** Replaces coarse guides by the guide_cells ones (see setGuideCoarseCells()); false if `ptc` stopped it. */
        bool refineGuides(const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * Pairs make way for one another from `current` (StepRecovery::yield, yield_cells > 0, several pairs); on
         * success the states are appended to the path.
         */
        bool yieldTo(const ompl::base::State *current);
        /**
         * Adds `path` to the problem definition (approximate with `distance` unless exact) and passes an exact
         * one to the intermediate-solution callback, if any; records its cost.
         */
        void reportSolution(const std::shared_ptr<ompl::geometric::PathGeometric> &path, bool exact, double distance);
        /** reportSolution() of an exact `path` whose cost under the objective is `cost`. */
        void reportExact(const std::shared_ptr<ompl::geometric::PathGeometric> &path, ompl::base::Cost cost);
        /** The anytime improvement of the exact `path` (setAnytime()); the best one becomes the planner's path. */
        void improvePath(const ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc);
        /** An RRT-Connect bridge from `current` to the goal; on success its states are appended to the path. */
        bool bridgeToGoal(const ompl::base::State *current, const ompl::base::PlannerTerminationCondition &ptc);
        void freeMemory();
        /** Zeroes the statistics of a solve() (steps, evaluations, waits, recoveries, bridges, yields, improvements). */
        void resetCounts();
        /** Declares the framework's parameters and progress properties (both constructors). */
        void declareFramework();

        StepOptimizerPtr optimizer_;
        std::string rule_;
        StepFitness fitness_;
        ompl::RNG rng_;
        /** The generator's seed at construction: clear() restores it, so that solve(), clear(), solve() repeats. */
        std::uint_fast32_t seed_{rng_.getLocalSeed()};
        StepSettings settings_{};
        unsigned int maxStalls_{10};
        unsigned int maxSteps_{1000};
        bool prioritised_{false};
        unsigned int stuckSteps_{8};
        unsigned int recoverySteps_{10};
        unsigned int bridgeIterations_{100000};
        unsigned int yieldCells_{20000};
        bool anytime_{true};
        unsigned int anytimePatience_{3};
        bool anytimePartial_{true};
        PairGuideOptions guideOptions_{};
        unsigned int guideCoarseCells_{kDefaultGuideCoarseCells};
        /** True while the run plans with the coarse guides (guide_coarse_cells). */
        bool coarseGuides_{false};
        unsigned int candidateSamples_{8};
        unsigned int guideThreads_{1};
        unsigned int evaluationsPerStep_{kDefaultEvaluationsPerStep};
        unsigned int stepPatience_{kDefaultStepPatience};
        bool skipUnchanged_{true};

        // The problem being solved (set in prepare()): the goal state (owned; null if the goal cannot give one),
        // the encoding, its robot-pair view (null on a generic space) and what recovers a stuck search.
        ompl::base::State *goalState_{nullptr};
        std::unique_ptr<StepEncoding> encoding_;
        PairEncoding *pairs_{nullptr};
        std::unique_ptr<StepRecovery> recovery_;
        /** True while a step's search checks the motion to every candidate (after a refused motion). */
        bool strictMotion_{false};
        /** Bridges a run may try where the guides reach every pair. */
        static constexpr unsigned int kBridgeAttempts = 3;
        /** Yields a run may make, per pair. */
        static constexpr unsigned int kYieldsPerPair = 2;

        // The path and the sampled candidates (owned), and the anytime improvement's best path (owned; empty
        // when there is none).
        std::vector<ompl::base::State *> path_;
        std::vector<ompl::base::State *> improved_;
        std::vector<std::pair<std::size_t, ompl::base::State *>> candidates_;
        bool exact_{false};

        std::atomic<unsigned long> steps_{0};
        std::atomic<unsigned long> evaluations_{0};
        std::atomic<unsigned long> stalls_{0};
        std::atomic<double> bestDistance_{0.0};
        std::atomic<unsigned long> recoveries_{0};
        std::atomic<unsigned long> bridges_{0};
        std::atomic<unsigned long> yields_{0};
        std::atomic<unsigned long> improvements_{0};
        std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
        std::atomic<double> guideSeconds_{0.0};
        std::atomic<unsigned long> guideBytes_{0};
        std::atomic<unsigned long> refinements_{0};
    };

    using StepwisePlannerPtr = std::shared_ptr<StepwisePlanner>;
}  // namespace twinmcs
