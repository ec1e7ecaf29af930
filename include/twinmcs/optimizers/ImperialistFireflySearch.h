// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/StepOptimizer.h>

#include <cstddef>
#include <memory>

namespace twinmcs
{
    /**
     * The ICFA competitor: the imperialist competitive algorithm with firefly motion in place of
     * assimilation, after A. K. Sadhu, P. Rakshit and A. Konar, "A modified imperialist competitive algorithm
     * for multi-robot stick-carrying application", Robotics and Autonomous Systems 76, 2016. Its parts:
     * E. Atashpaz-Gargari and C. Lucas, "Imperialist competitive algorithm: an algorithm for optimization
     * inspired by imperialistic competition", IEEE Congress on Evolutionary Computation, 2007,
     * doi 10.1109/CEC.2007.4425083 (ICA), and X.-S. Yang, "Firefly algorithms for multimodal optimization",
     * SAGA 2009, doi 10.1007/978-3-642-04944-6_14 (the firefly move, with the beta_min of Yang's later
     * papers).
     *
     * @par Algorithm (one minimize() call, i.e. one planning step)
     * N countries; country 0 is the problem's initial point (clipped onto the box), the others uniform in the
     * box. The M = min(N_imp, N - 1) best are the imperialists; every other country becomes a colony of an
     * imperialist drawn by roulette on the power exp(-a c / max|c|) (c the imperialist's cost, the maximum
     * taken over the imperialists; all powers equal when that maximum is 0). Reading: this is the exponential
     * power of docs/ALGORITHMS.md, not ICA's normalised cost c - max c, which gives the weakest imperialist no
     * colonies at all; an imperialist can still be dealt none, and is then absorbed in the first competition.
     * Each iteration (ICA's "decade"):
     * 1. Firefly move of every colony toward its imperialist, in coordinates normalised to the box
     *    (u = (x - lower) / (upper - lower); a variable of zero width stays fixed): with r the Euclidean
     *    distance of the normalised points and b = (beta0 - betaMin) exp(-gamma r^2) + betaMin, each
     *    component becomes u (1 - b) + u_imp b + a_FA (rand - 0.5) s, rand ~ U(0, 1) per component, with
     *    s = |u - u_imp| of that component (RandomWalk::Position, the reading of the paper's
     *    "position-dependent random walk"; default) or s = 1 (RandomWalk::Fixed, Yang's plain walk).
     * 2. Revolution: with probability revolutionProbability the moved colony also gets Gaussian noise of
     *    standard deviation revolutionScale * (upper - lower) on ceil(revolutionFraction * D) distinct
     *    components drawn at random, D the number of variables of positive width.
     * 3. The colony is clipped to the box and evaluated: one evaluation per colony and iteration, and a
     *    colony moves whatever its new cost (no greedy check, as in ICA).
     * 4. In every empire whose best colony is strictly better than its imperialist, the two swap roles.
     * 5. Total cost of every empire: imperialist cost + xi * mean colony cost (the imperialist cost alone for
     *    an empire without colonies).
     * 6. Imperialistic competition (when at least two empires are left): the weakest empire (largest total
     *    cost) loses its weakest colony to an empire drawn by roulette on exp(-a T / max|T|) (T the total
     *    costs) among the other empires; then every empire left without colonies is absorbed, its
     *    imperialist becoming a colony of an empire drawn the same way. Once a single empire is left, the
     *    competition stops and the iterations go on with the firefly move alone.
     * N to start and one evaluation per colony and iteration (N - empires), so the count per iteration grows
     * as empires are absorbed. The best point ever evaluated is returned (colonies move without a greedy
     * check, so it may no longer be a country).
     *
     * minimize() polls the termination condition before every evaluation but the first.
     */
    class ImperialistFireflySearch : public StepOptimizer
    {
    public:
        /** The random term of the firefly move. */
        enum class RandomWalk
        {
            /** a_FA (rand - 0.5) |u - u_imp| per component: the "position-dependent random walk" (default). */
            Position,
            /** a_FA (rand - 0.5): Yang's walk, independent of the distance to the imperialist. */
            Fixed
        };

        /**
         * ICFA with the defaults: 25 countries, 4 imperialists, 50 iterations, beta0 = 1, betaMin = 0.2,
         * gamma = 1, a_FA = 0.5, RandomWalk::Position, revolution probability 0.05, scale 0.1, fraction 0.1,
         * xi = 0.2, power exponent a = 1.
         */
        ImperialistFireflySearch();

        /** "ICFA". */
        const char *name() const override;

        /**
         * @copydoc StepOptimizer::minimize
         * An initial point outside the box is clipped onto it.
         * @throws ompl::Exception also if the problem has no variables, a bound or the initial point is not
         *         finite, or the fitness is empty.
         */
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &ptc) const override;
        /** The table: population, imperialists, max_iterations, beta0, beta_min, gamma, randomization, random_walk, revolution_probability, revolution_scale, revolution_fraction, colony_cost_weight, power_exponent. */
        void declareParameters(OptimizerParameters &table) override;

        /**
         * N, the number of countries (imperialists and colonies).
         * @throws ompl::Exception naming countryCount and the value if count < 2.
         */
        void setCountryCount(std::size_t count);
        /** N, >= 2; default 25. */
        std::size_t getCountryCount() const { return countryCount_; }

        /**
         * N_imp, the number of imperialists at the start of a search; a search uses min(N_imp, N - 1), so
         * that there is at least one colony.
         * @throws ompl::Exception naming imperialistCount and the value if count < 1.
         */
        void setImperialistCount(std::size_t count);
        /** N_imp, >= 1; default 4. */
        std::size_t getImperialistCount() const { return imperialistCount_; }

        /**
         * The iteration (decade) budget of one minimize() call (a problem's evaluation budget, when set,
         * replaces it).
         * @throws ompl::Exception naming maxIterations and the value if iterations < 1.
         */
        void setMaxIterations(std::size_t iterations);
        /** The iteration budget, >= 1; default 50. */
        std::size_t getMaxIterations() const { return maxIterations_; }

        /**
         * beta0, the attractiveness at distance 0 (the fraction of the way to the imperialist a colony on top
         * of it would move; dimensionless).
         * @throws ompl::Exception naming beta0 and the value unless in [0, 1].
         */
        void setBeta0(double beta0);
        /** beta0, in [0, 1]; default 1. */
        double getBeta0() const { return beta0_; }

        /**
         * betaMin, the attractiveness far from the imperialist (dimensionless).
         * @throws ompl::Exception naming betaMin and the value unless in [0, 1].
         */
        void setBetaMin(double betaMin);
        /** betaMin, in [0, 1]; default 0.2. */
        double getBetaMin() const { return betaMin_; }

        /**
         * gamma, the light absorption coefficient of exp(-gamma r^2), r in box-normalised units (0: the
         * attractiveness is beta0 at every distance).
         * @throws ompl::Exception naming gamma and the value unless finite and >= 0.
         */
        void setGamma(double gamma);
        /** gamma, >= 0; default 1. */
        double getGamma() const { return gamma_; }

        /**
         * a_FA, the scale of the random term of the firefly move, in box-normalised units.
         * @throws ompl::Exception naming randomization and the value unless finite and >= 0.
         */
        void setRandomization(double scale);
        /** a_FA, >= 0; default 0.5. */
        double getRandomization() const { return randomization_; }

        /** The form of the random term (see RandomWalk). */
        void setRandomWalk(RandomWalk walk) { randomWalk_ = walk; }
        /** Default RandomWalk::Position. */
        RandomWalk getRandomWalk() const { return randomWalk_; }

        /**
         * The probability that a colony revolts (gets Gaussian noise after its move), per colony and iteration.
         * @throws ompl::Exception naming revolutionProbability and the value unless in [0, 1].
         */
        void setRevolutionProbability(double p);
        /** In [0, 1]; default 0.05. */
        double getRevolutionProbability() const { return revolutionProbability_; }

        /**
         * The standard deviation of the revolution noise as a fraction of each variable's width
         * (upper - lower).
         * @throws ompl::Exception naming revolutionScale and the value unless finite and > 0.
         */
        void setRevolutionScale(double scale);
        /** > 0; default 0.1. */
        double getRevolutionScale() const { return revolutionScale_; }

        /**
         * The fraction of the variables (of positive width) a revolution changes: ceil(fraction * D) of them.
         * @throws ompl::Exception naming revolutionFraction and the value unless in (0, 1].
         */
        void setRevolutionFraction(double fraction);
        /** In (0, 1]; default 0.1. */
        double getRevolutionFraction() const { return revolutionFraction_; }

        /**
         * xi, the weight of the mean colony cost in an empire's total cost.
         * @throws ompl::Exception naming colonyCostWeight and the value unless in [0, 1].
         */
        void setColonyCostWeight(double xi);
        /** xi, in [0, 1]; default 0.2. */
        double getColonyCostWeight() const { return colonyCostWeight_; }

        /**
         * a, the exponent of the power exp(-a c / max|c|) that deals out the colonies and draws the winner of
         * the competition (larger: the strong empires win more often).
         * @throws ompl::Exception naming powerExponent and the value unless finite and > 0.
         */
        void setPowerExponent(double a);
        /** a, > 0; default 1. */
        double getPowerExponent() const { return powerExponent_; }

    private:
        std::size_t countryCount_{25};
        std::size_t imperialistCount_{4};
        std::size_t maxIterations_{50};
        double beta0_{1.0};
        double betaMin_{0.2};
        double gamma_{1.0};
        double randomization_{0.5};
        RandomWalk randomWalk_{RandomWalk::Position};
        double revolutionProbability_{0.05};
        double revolutionScale_{0.1};
        double revolutionFraction_{0.1};
        double colonyCostWeight_{0.2};
        double powerExponent_{1.0};
    };

    using ImperialistFireflySearchPtr = std::shared_ptr<ImperialistFireflySearch>;
}  // namespace twinmcs
