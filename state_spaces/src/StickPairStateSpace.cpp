// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/state_spaces/StickPairStateSpace.h>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <string>

namespace twinmcs
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();

        std::string describe(const char *name, double value)
        {
            return std::string(name) + " " + std::to_string(value);
        }

        /** Projects a pair state onto its stick centre (x, y), px. */
        class StickPairCenterProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit StickPairCenterProjection(const ompl::base::StateSpace *space) : ProjectionEvaluator(space)
            {
            }

            unsigned int getDimension() const override
            {
                return 2;
            }

            void defaultCellSizes() override
            {
                bounds_ = space_->as<ompl::base::CompoundStateSpace>()
                              ->as<ompl::base::RealVectorStateSpace>(StickPairStateSpace::kCenter)
                              ->getBounds();
                cellSizes_.resize(2);
                for (unsigned int k = 0; k < 2; ++k)
                {
                    cellSizes_[k] = (bounds_.high[k] - bounds_.low[k]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
                }
            }

            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const auto *pair = state->as<StickPairStateSpace::StateType>();
                projection(0) = pair->centerX();
                projection(1) = pair->centerY();
            }
        };
    }  // namespace

    Eigen::Vector2d StickPairStateSpace::StateType::robotI() const
    {
        return center() - 0.5 * separation() * Eigen::Vector2d(std::cos(heading()), std::sin(heading()));
    }

    Eigen::Vector2d StickPairStateSpace::StateType::robotJ() const
    {
        return center() + 0.5 * separation() * Eigen::Vector2d(std::cos(heading()), std::sin(heading()));
    }

    void StickPairStateSpace::StateType::setHeading(double heading)
    {
        double wrapped = std::fmod(heading, 2.0 * kPi);
        if (wrapped < -kPi)
        {
            wrapped += 2.0 * kPi;
        }
        else if (wrapped >= kPi)
        {
            wrapped -= 2.0 * kPi;
        }
        as<ompl::base::SO2StateSpace::StateType>(kHeading)->value = wrapped;
    }

    void StickPairStateSpace::StateType::setRobots(const Eigen::Vector2d &i, const Eigen::Vector2d &j)
    {
        const Eigen::Vector2d mid = 0.5 * (i + j);
        const Eigen::Vector2d d = j - i;
        setCenter(mid.x(), mid.y());
        setHeading(std::atan2(d.y(), d.x()));
        setSeparation(d.norm());
    }

    StickPairStateSpace::StickPairStateSpace(double length, double tolerance, double reach)
      : length_(length), tolerance_(tolerance), reach_(reach)
    {
        if (!std::isfinite(length) || !std::isfinite(tolerance) || !std::isfinite(reach))
        {
            throw ompl::Exception("StickPairStateSpace", "length, tolerance and reach must be finite, given " +
                                                             describe("length", length) + ", " +
                                                             describe("tolerance", tolerance) + ", " +
                                                             describe("reach", reach));
        }
        if (!(tolerance > 0.0))
        {
            throw ompl::Exception("StickPairStateSpace",
                                  "tolerance must be positive, given " + std::to_string(tolerance));
        }
        if (!(length > tolerance))
        {
            throw ompl::Exception("StickPairStateSpace", "length must exceed the tolerance " +
                                                             std::to_string(tolerance) + ", given " +
                                                             std::to_string(length));
        }
        if (!(reach >= 0.5 * (length + tolerance)))
        {
            throw ompl::Exception("StickPairStateSpace", "reach must be at least (length + tolerance) / 2 = " +
                                                             std::to_string(0.5 * (length + tolerance)) +
                                                             ", given " + std::to_string(reach));
        }

        setName("StickPair" + getName());
        addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(2), 1.0);
        addSubspace(std::make_shared<ompl::base::SO2StateSpace>(), reach);
        auto separation = std::make_shared<ompl::base::RealVectorStateSpace>(1);
        separation->setBounds(length - tolerance, length + tolerance);
        addSubspace(separation, 0.5);
        lock();
    }

    void StickPairStateSpace::setCenterBounds(double xmin, double ymin, double xmax, double ymax)
    {
        if (!std::isfinite(xmin) || !std::isfinite(ymin) || !std::isfinite(xmax) || !std::isfinite(ymax) ||
            !(xmin < xmax) || !(ymin < ymax))
        {
            throw ompl::Exception("StickPairStateSpace",
                                  "centre bounds need finite xmin < xmax and ymin < ymax, given [" +
                                      std::to_string(xmin) + ", " + std::to_string(ymin) + ", " +
                                      std::to_string(xmax) + ", " + std::to_string(ymax) + "]");
        }
        ompl::base::RealVectorBounds bounds(2);
        bounds.low = {xmin, ymin};
        bounds.high = {xmax, ymax};
        as<ompl::base::RealVectorStateSpace>(kCenter)->setBounds(bounds);
    }

    ompl::base::State *StickPairStateSpace::allocState() const
    {
        auto *state = new StateType();
        allocStateComponents(state);
        return state;
    }

    void StickPairStateSpace::freeState(ompl::base::State *state) const
    {
        CompoundStateSpace::freeState(state);
    }

    void StickPairStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<StickPairCenterProjection>(this));
    }
}  // namespace twinmcs
