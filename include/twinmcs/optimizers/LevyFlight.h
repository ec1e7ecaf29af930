// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/RandomNumbers.h>

namespace twinmcs
{
    /**
     * The scale of the numerator in Mantegna's algorithm for Levy-stable steps:
     * sigma_u = (Gamma(1 + beta) sin(pi beta / 2) / (Gamma((1 + beta) / 2) beta 2^((beta - 1) / 2)))^(1 / beta).
     * sigma_u(1.5) = 0.6965745025576967; sigma_u(1) = 1 (the Cauchy case).
     * @param beta the stability index, in (0, 2). At beta = 2 the formula degenerates (sin(pi) = 0, so
     *        sigma_u = 0): the Gaussian limit is not reached by Mantegna's algorithm.
     * @throws ompl::Exception naming beta and its value if beta is not in (0, 2).
     */
    double mantegnaSigma(double beta);

    /**
     * Levy-flight steps by Mantegna's algorithm (R. N. Mantegna, "Fast, accurate algorithm for numerical
     * simulation of Levy stable stochastic processes", Phys. Rev. E 49, 1994, doi 10.1103/PhysRevE.49.4677),
     * as used by Yang & Deb's cuckoo search: step = u / |v|^(1 / beta), u ~ N(0, sigma_u^2), v ~ N(0, 1).
     * The step is dimensionless and symmetric; its density has the power-law tail |s|^-(1 + beta).
     *
     * Valid range: beta in (0, 2), the range of Mantegna's formula (at beta = 2, sigma_u = 0). The paper's
     * "1 < beta < 3" (Eq. 3) reads as the exponent of the density tail, 1 + beta, which is the same range.
     * Cuckoo search uses beta = 1.5.
     */
    class LevyFlight
    {
    public:
        /**
         * @param beta the stability index, in (0, 2).
         * @throws ompl::Exception naming beta and its value if beta is not in (0, 2).
         */
        explicit LevyFlight(double beta);

        /**
         * One step, always finite: a v so close to 0 that the quotient is not finite is redrawn. Draws two
         * (rarely more) Gaussians from `rng`.
         */
        double sample(ompl::RNG &rng) const;

        /** The stability index beta, in (0, 2). */
        double beta() const { return beta_; }

        /** Mantegna's sigma_u for beta (> 0). */
        double sigma() const { return sigma_; }

    private:
        double beta_;
        double sigma_;
        double inverseBeta_;
    };
}  // namespace twinmcs
