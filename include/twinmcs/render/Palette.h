// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>

namespace twinmcs
{
    /** A colour, each channel in [0, 1]. */
    struct Rgb
    {
        ///@{
        /** Red, green and blue, in [0, 1]. */
        double r;
        double g;
        double b;
        ///@}
    };

    /**
     * The Tableau 10 palette (blue, orange, green, red, purple, brown, pink, grey, olive, cyan), shared by the
     * scenario pictures (pair colours) and the benchmark charts (one colour per planner).
     */
    inline constexpr std::array<Rgb, 10> kTableau10{{{0.122, 0.467, 0.706},
                                                     {1.000, 0.498, 0.055},
                                                     {0.173, 0.627, 0.173},
                                                     {0.839, 0.153, 0.157},
                                                     {0.580, 0.404, 0.741},
                                                     {0.549, 0.337, 0.294},
                                                     {0.890, 0.467, 0.761},
                                                     {0.498, 0.498, 0.498},
                                                     {0.737, 0.741, 0.133},
                                                     {0.090, 0.745, 0.812}}};

    /** Text and secondary text, for pictures and charts alike. */
    inline constexpr Rgb kTextColour{0.13, 0.13, 0.13};
    inline constexpr Rgb kMutedTextColour{0.45, 0.45, 0.45};
}  // namespace twinmcs
