// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace twinmcs
{
    /**
     * The stick each pair carries: the rectangle between the two robot centres, `width` wide, whose
     * length (the centre distance) may differ from `length` by at most `tolerance` (all px).
     */
    class StickSpec
    {
    public:
        /** The length tolerance of a scenario that gives none, px. */
        static constexpr double kDefaultTolerance = 0.5;

        /** @throws ModelError unless all three are finite and positive and tolerance < length. */
        StickSpec(double length, double width, double tolerance = kDefaultTolerance);

        /** Nominal centre distance l_stick, px. */
        double length() const { return length_; }
        /** Width of the stick rectangle, px. */
        double width() const { return width_; }
        /** Allowed |centre distance - length|, px. */
        double tolerance() const { return tolerance_; }
        /** Smallest allowed centre distance, px. */
        double minSeparation() const { return length_ - tolerance_; }
        /** Largest allowed centre distance, px. */
        double maxSeparation() const { return length_ + tolerance_; }

    private:
        double length_;
        double width_;
        double tolerance_;
    };
}  // namespace twinmcs
