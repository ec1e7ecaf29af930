// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <Eigen/Core>

#include <memory>

namespace twinmcs
{
    /**
     * The configuration of one robot pair carrying its stick: the stick centre (the midpoint of the robot
     * centres) in R^2 (px), its heading in SO(2) (rad, from robot i to robot j) and the centre distance in
     * [length - tolerance, length + tolerance] (px).
     *
     * The distance is the weighted sum |dc| + reach * |dheading| + 0.5 * |dseparation|, where `reach` is the
     * largest distance of any point of the pair (discs and stick) from the stick centre. With the
     * interpolation of FORMATS.md section 2 (centre and separation linear, heading along the shorter arc,
     * exactly what the subspaces do) it bounds how far any point of the pair moves along the motion, which
     * is what makes clearance-based motion checks certified. OMPL's SE2 weight of 0.5 on heading does not.
     */
    class StickPairStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        ///@{
        /** Subspace indices. */
        static constexpr unsigned int kCenter = 0;
        static constexpr unsigned int kHeading = 1;
        static constexpr unsigned int kSeparation = 2;
        ///@}

        /** A pair state with named accessors. */
        class StateType : public ompl::base::CompoundStateSpace::StateType
        {
        public:
            ///@{
            /** A coordinate of the stick centre, px. */
            double centerX() const { return as<ompl::base::RealVectorStateSpace::StateType>(kCenter)->values[0]; }
            double centerY() const { return as<ompl::base::RealVectorStateSpace::StateType>(kCenter)->values[1]; }
            ///@}
            /** Stick centre, px. */
            Eigen::Vector2d center() const { return {centerX(), centerY()}; }
            /** Heading from robot i to robot j, rad in [-pi, pi) (the bounds of OMPL 1.5's SO2 space). */
            double heading() const { return as<ompl::base::SO2StateSpace::StateType>(kHeading)->value; }
            /** Centre distance, px. */
            double separation() const { return as<ompl::base::RealVectorStateSpace::StateType>(kSeparation)->values[0]; }
            /** Centre of robot i, px. */
            Eigen::Vector2d robotI() const;
            /** Centre of robot j, px. */
            Eigen::Vector2d robotJ() const;

            /** Sets the stick centre, px. */
            void setCenter(double x, double y)
            {
                as<ompl::base::RealVectorStateSpace::StateType>(kCenter)->values[0] = x;
                as<ompl::base::RealVectorStateSpace::StateType>(kCenter)->values[1] = y;
            }
            /** Sets the heading (rad, any finite value), wrapped into [-pi, pi). */
            void setHeading(double heading);
            /** Sets the centre distance, px. */
            void setSeparation(double separation)
            {
                as<ompl::base::RealVectorStateSpace::StateType>(kSeparation)->values[0] = separation;
            }
            /** Sets the pose whose robot centres are i and j (px). */
            void setRobots(const Eigen::Vector2d &i, const Eigen::Vector2d &j);
        };

        /**
         * @param length nominal centre distance, px; @param tolerance allowed deviation from it, px;
         * @param reach the largest distance of any point of the pair from the stick centre at the largest
         *        separation, px (PairGeometry::reach(length + tolerance)); it weights the heading.
         * @throws ompl::Exception unless length > tolerance > 0 and reach >= (length + tolerance) / 2, all finite.
         */
        StickPairStateSpace(double length, double tolerance, double reach);
        ~StickPairStateSpace() override = default;

        /** Bounds of the stick centre, px. @throws ompl::Exception unless xmin < xmax and ymin < ymax. */
        void setCenterBounds(double xmin, double ymin, double xmax, double ymax);

        /** The nominal centre distance, px. */
        double length() const { return length_; }
        /** The allowed deviation from it, px. */
        double tolerance() const { return tolerance_; }
        /** The heading's weight in the distance, px (see the constructor). */
        double reach() const { return reach_; }

        /** Allocates a StateType (as OMPL's SE2StateSpace does), so that `as<StateType>()` is well defined. */
        ompl::base::State *allocState() const override;
        /** Frees a state allocState() made. */
        void freeState(ompl::base::State *state) const override;

        /** Registers the stick centre (x, y) as the default projection (for KPIECE, SBL, ProjEST, ...). */
        void registerProjections() override;

    private:
        double length_;
        double tolerance_;
        double reach_;
    };

    using StickPairStateSpacePtr = std::shared_ptr<StickPairStateSpace>;
}  // namespace twinmcs
