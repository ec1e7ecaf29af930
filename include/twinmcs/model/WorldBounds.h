// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

namespace twinmcs
{
    /** The axis-aligned rectangle of the world (px). Every robot and stick must stay strictly inside it. */
    class WorldBounds
    {
    public:
        /**
         * @param xmin,ymin,xmax,ymax corners in px.
         * @throws ModelError if a value is not finite ("bounds") or xmin >= xmax or ymin >= ymax.
         */
        WorldBounds(double xmin, double ymin, double xmax, double ymax);

        ///@{
        /** A corner's coordinate, px. */
        double xmin() const { return xmin_; }
        double ymin() const { return ymin_; }
        double xmax() const { return xmax_; }
        double ymax() const { return ymax_; }
        ///@}
        /** Width (x extent) in px. */
        double width() const { return xmax_ - xmin_; }
        /** Height (y extent) in px. */
        double height() const { return ymax_ - ymin_; }

    private:
        double xmin_, ymin_, xmax_, ymax_;
    };
}  // namespace twinmcs
