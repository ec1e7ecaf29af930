// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/validity/PlanValidator.h>

#include <twinmcs/collision/ConvexDecomposition.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/PairTrajectory.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kFormat = "twinmcs-plan/1";
        // The bisection stops when the growth delta falls below this, px.
        constexpr double kResolution = 1e-5;
        // Added to every grown shape: FCL's boolean answer is not reliable at exact contact, px.
        constexpr double kContactPadding = 1e-6;
        // How far a plan's first waypoint may be from the scenario start, px.
        constexpr double kStartTolerance = 1e-6;
        // Rounding slack on the centre distance and goal checks, px.
        constexpr double kRoundingSlack = 1e-9;
        // Relative slack on the speed limit.
        constexpr double kSpeedSlack = 1e-9;
        // Every shape is a prism over z in [-1, 1], px.
        constexpr double kSlabHeight = 2.0;

        // A number for messages, with up to `digits` significant digits.
        std::string num(double value, int digits = 9)
        {
            std::ostringstream out;
            out.precision(digits);
            out << value;
            return out.str();
        }

        std::string point(const Vec2 &p)
        {
            return "[" + num(p.x()) + ", " + num(p.y()) + "]";
        }

        std::string quoted(const std::string &text)
        {
            return "\"" + text + "\"";
        }

        // How far the last waypoint of a pair is from the goal `spec`, or nothing if it is within `tolerance`.
        std::optional<GoalMiss> endMiss(const PairSpec &spec, const Waypoint &last, double tolerance)
        {
            const Vec2 endI(last[1], last[2]), endJ(last[3], last[4]);
            GoalMiss miss{spec.name(), (endI - spec.goal().i).norm(), (endJ - spec.goal().j).norm()};
            if (miss.distance() > tolerance + kRoundingSlack)
                return miss;
            return std::nullopt;
        }

        /** An axis-aligned box in the plane, px. */
        struct Box2
        {
            Vec2 min;
            Vec2 max;

            /** True if the closed boxes share a point. */
            bool meets(const Box2 &other) const
            {
                return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
                       other.min.y() <= max.y();
            }

            Box2 shifted(const Vec2 &by) const
            {
                return {min + by, max + by};
            }
        };

        Box2 boxAround(const std::vector<Vec2> &points)
        {
            Box2 box{points.front(), points.front()};
            for (const Vec2 &p : points)
            {
                box.min = box.min.cwiseMin(p);
                box.max = box.max.cwiseMax(p);
            }
            return box;
        }

        fcl::Transform3d planarTransform(const Vec2 &position, double angle)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            tf.translation() = Eigen::Vector3d(position.x(), position.y(), 0.0);
            return tf;
        }

        bool collide(const fcl::CollisionGeometryd &a, const fcl::Transform3d &ta, const fcl::CollisionGeometryd &b,
                     const fcl::Transform3d &tb)
        {
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            return fcl::collide(&a, ta, &b, tb, request, result) > 0;
        }

        /** A convex polygon (counter-clockwise, px) as an FCL prism, its vertices relative to `origin`. */
        std::shared_ptr<const fcl::CollisionGeometryd> prism(const std::vector<Vec2> &polygon, const Vec2 &origin)
        {
            const int n = static_cast<int>(polygon.size());
            auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
            for (double z : {-0.5 * kSlabHeight, 0.5 * kSlabHeight})
                for (const Vec2 &p : polygon)
                    vertices->emplace_back(p.x() - origin.x(), p.y() - origin.y(), z);
            // Faces as FCL encodes them: a count, then indices counter-clockwise seen from outside.
            auto faces = std::make_shared<std::vector<int>>();
            faces->push_back(n);
            for (int k = 0; k < n; ++k)
                faces->push_back(n + k);
            faces->push_back(n);
            for (int k = n - 1; k >= 0; --k)
                faces->push_back(k);
            for (int k = 0; k < n; ++k)
            {
                const int next = (k + 1) % n;
                faces->insert(faces->end(), {4, k, next, n + next, n + k});
            }
            return std::make_shared<const fcl::Convexd>(vertices, n + 2, faces, true);
        }

        /** One convex piece of an obstacle as FCL geometry, placed as at t = 0. */
        struct Piece
        {
            std::size_t obstacle;
            std::shared_ptr<const fcl::CollisionGeometryd> geometry;
            Vec2 position;  // of the geometry's frame at t = 0, px
            double angle;   // of the geometry's frame, rad
            Box2 bounds;    // at t = 0
        };

        /** The two discs and the stick of a pair at one pose, each grown by `inflation` px, as FCL shapes. */
        class PairSolid
        {
        public:
            PairSolid(const PairPose &pose, double radius, double width, double inflation)
              : disc_(radius + inflation, kSlabHeight)
              , stick_(pose.separation + 2.0 * inflation, width + 2.0 * inflation, kSlabHeight)
              , discI_(planarTransform(pose.robotI(), 0.0))
              , discJ_(planarTransform(pose.robotJ(), 0.0))
              , stickPose_(planarTransform(pose.center, pose.heading))
            {
                const double r = radius + inflation;
                const double c = std::abs(std::cos(pose.heading)), s = std::abs(std::sin(pose.heading));
                const double hl = 0.5 * pose.separation + inflation, hw = 0.5 * width + inflation;
                const Vec2 stickHalf(c * hl + s * hw, s * hl + c * hw);
                const Vec2 discHalf(r, r);
                const Vec2 i = pose.robotI(), j = pose.robotJ();
                bounds_.min = (pose.center - stickHalf).cwiseMin(i - discHalf).cwiseMin(j - discHalf);
                bounds_.max = (pose.center + stickHalf).cwiseMax(i + discHalf).cwiseMax(j + discHalf);
            }

            /** The smallest axis-aligned box holding the grown shapes. */
            const Box2 &bounds() const
            {
                return bounds_;
            }

            bool collides(const fcl::CollisionGeometryd &geometry, const fcl::Transform3d &tf) const
            {
                return collide(disc_, discI_, geometry, tf) || collide(disc_, discJ_, geometry, tf) ||
                       collide(stick_, stickPose_, geometry, tf);
            }

            bool collides(const PairSolid &other) const
            {
                return bounds_.meets(other.bounds_) &&
                       (other.collides(disc_, discI_) || other.collides(disc_, discJ_) ||
                        other.collides(stick_, stickPose_));
            }

        private:
            fcl::Cylinderd disc_;
            fcl::Boxd stick_;
            fcl::Transform3d discI_;
            fcl::Transform3d discJ_;
            fcl::Transform3d stickPose_;
            Box2 bounds_;
        };

        /** A pair of the plan that is well formed enough to simulate. */
        struct Track
        {
            std::string name;
            PairTrajectory trajectory;
        };

        /** How a pair moves on the segment holding time t: constant rates (px/s, rad/s). */
        struct SegmentRates
        {
            Vec2 centerVelocity{Vec2::Zero()};
            double turnRate{0.0};
            double stretchRate{0.0};
            double maxSeparation{0.0};
        };

        // The waypoint segment [k - 1, k] holding t, or 0 if t is at or after the end.
        std::size_t segmentAt(const PairTrajectory &trajectory, double t)
        {
            const auto &w = trajectory.waypoints();
            if (w.size() < 2 || t >= trajectory.endTime())
                return 0;
            const auto upper =
                std::upper_bound(w.begin(), w.end(), t, [](double value, const Waypoint &p) { return value < p[0]; });
            return std::max<std::size_t>(static_cast<std::size_t>(upper - w.begin()), 1);
        }

        SegmentRates ratesOfSegment(const PairTrajectory &trajectory, std::size_t k)
        {
            SegmentRates rates;
            if (k == 0)
            {
                rates.maxSeparation = trajectory.poseAtWaypoint(trajectory.waypoints().size() - 1).separation;
                return rates;
            }
            const Waypoint &a = trajectory.waypoints()[k - 1], &b = trajectory.waypoints()[k];
            const double dt = b[0] - a[0];
            const PairPose from = PairTrajectory::poseOf(a), to = PairTrajectory::poseOf(b);
            rates.centerVelocity = (to.center - from.center) / dt;
            rates.turnRate = PairTrajectory::headingDelta(from.heading, to.heading) / dt;
            rates.stretchRate = (to.separation - from.separation) / dt;
            rates.maxSeparation = std::max(from.separation, to.separation);
            return rates;
        }

        // The bound of FORMATS.md: no point of the pair moves faster than this (px/s) on the segment.
        double sweepRate(const SegmentRates &rates, double radius, double width)
        {
            const double half = 0.5 * rates.maxSeparation;
            const double reach = std::max(half + radius, std::hypot(half, 0.5 * width));
            return rates.centerVelocity.norm() + std::abs(rates.turnRate) * reach + 0.5 * std::abs(rates.stretchRate);
        }

        enum class Contact
        {
            Overlap,
            TooClose,
            // The work budget was spent before the interval was certified or a contact found.
            Unverified
        };

        /** The interval splits left to one validate() call. */
        class WorkBudget
        {
        public:
            explicit WorkBudget(std::size_t splits) : size_(splits), left_(splits)
            {
            }

            /** The splits the budget started with. */
            std::size_t size() const
            {
                return size_;
            }

            /** Takes one split; false (and nothing taken) once the budget is spent. */
            bool take()
            {
                if (left_ == 0)
                {
                    exhausted_ = true;
                    return false;
                }
                --left_;
                return true;
            }

            /** True once a split was refused. */
            bool exhausted() const
            {
                return exhausted_;
            }

        private:
            std::size_t size_;
            std::size_t left_;
            bool exhausted_{false};
        };

        struct Finding
        {
            double time;
            Contact contact;
        };

        // The first contact on [t0, t1] of a moving set whose points move at most `rate` px/s, by bisection
        // in time order. touches(t, g) says whether the set at t, grown by g px, touches what it is checked
        // against; touches(t, 0) is the exact test.
        // Each split of an interval takes one unit of `budget`; once it is spent, the interval is an Unverified
        // finding.
        template <typename Touches>
        std::optional<Finding> firstContact(double t0, double t1, double rate, const Touches &touches,
                                            WorkBudget &budget)
        {
            const double tm = t0 + 0.5 * (t1 - t0);
            const double delta = 0.5 * (t1 - t0) * rate;
            if (!touches(tm, delta + kContactPadding))
                return std::nullopt;
            if (delta < kResolution || !(t0 < tm && tm < t1))
                return Finding{tm, touches(tm, 0.0) ? Contact::Overlap : Contact::TooClose};
            if (!budget.take())
                return Finding{t0, Contact::Unverified};
            if (auto left = firstContact(t0, tm, rate, touches, budget))
                return left;
            if (touches(tm, 0.0))
                return Finding{tm, Contact::Overlap};
            return firstContact(tm, t1, rate, touches, budget);
        }

        std::string unverifiedText(const std::string &pair, const std::string &what, double time,
                                   const WorkBudget &budget)
        {
            return "checking " + pair + " " + what + " was stopped at t=" + num(time) + ": the work budget of " +
                   std::to_string(budget.size()) +
                   " interval splits is spent (the plan stays very close to something for long stretches), so "
                   "the rest of the plan is not certified";
        }

        std::string contactText(const std::string &pair, const std::string &other, const Finding &finding)
        {
            if (finding.contact == Contact::Overlap)
                return pair + " overlaps " + other + " at t=" + num(finding.time);
            return pair + " comes within 1e-5 px of " + other + " at t=" + num(finding.time) +
                   " (clearance below 1e-5 px)";
        }

        struct SpeedFinding
        {
            double time;
            double speed;
            char robot;
            // False if the work budget was spent first: the interval from `time` on is not certified.
            bool verified{true};
        };

        // The speeds of robot i and robot j at time t on the segment with `rates`, px/s: the centre velocity
        // minus and plus (ds/dt / 2) * a + (dtheta/dt * s / 2) * n, with a the heading axis, n its normal.
        SpeedFinding robotSpeedAt(const PairTrajectory &trajectory, const SegmentRates &rates, double t)
        {
            const PairPose pose = trajectory.poseAt(t);
            const Vec2 a = pose.axis(), n(-a.y(), a.x());
            const Vec2 relative = 0.5 * rates.stretchRate * a + 0.5 * rates.turnRate * pose.separation * n;
            const double speedI = (rates.centerVelocity - relative).norm();
            const double speedJ = (rates.centerVelocity + relative).norm();
            return speedI >= speedJ ? SpeedFinding{t, speedI, 'i', true} : SpeedFinding{t, speedJ, 'j', true};
        }

        // The first instant on [t0, t1] of segment `rates` where a robot centre is faster than maxSpeed (with
        // the relative slack). The robot velocities, seen in the stick's frame, are a vector of fixed length
        // |dc/dt| turning at -dtheta/dt plus (+-ds/dt / 2, +-dtheta/dt * s / 2), which changes at
        // dtheta/dt * ds/dt / 2: so |v| changes at most at |dtheta/dt| * (|dc/dt| + |ds/dt| / 2) px/s^2.
        std::optional<SpeedFinding> firstTooFast(const PairTrajectory &trajectory, const SegmentRates &rates,
                                                 double t0, double t1, double maxSpeed, WorkBudget &budget)
        {
            const double limit = maxSpeed * (1.0 + kSpeedSlack);
            const double change =
                std::abs(rates.turnRate) * (rates.centerVelocity.norm() + 0.5 * std::abs(rates.stretchRate));
            const double tm = t0 + 0.5 * (t1 - t0);
            const SpeedFinding here = robotSpeedAt(trajectory, rates, tm);
            const double bound = 0.5 * (t1 - t0) * change;
            if (here.speed + bound <= limit)
                return std::nullopt;
            if (bound <= maxSpeed * kSpeedSlack || !(t0 < tm && tm < t1))
                return here.speed > limit ? std::optional<SpeedFinding>(here) : std::nullopt;
            if (!budget.take())
                return SpeedFinding{t0, 0.0, 'i', false};
            if (auto left = firstTooFast(trajectory, rates, t0, tm, maxSpeed, budget))
                return left;
            if (here.speed > limit)
                return here;
            return firstTooFast(trajectory, rates, tm, t1, maxSpeed, budget);
        }

        // The fastest robot on [t0, t1] among evenly spaced samples and `known`, for the message.
        SpeedFinding sampledPeak(const PairTrajectory &trajectory, const SegmentRates &rates, double t0, double t1,
                                 const SpeedFinding &known)
        {
            constexpr int kSamples = 256;
            SpeedFinding peak = known;
            for (int k = 0; k <= kSamples; ++k)
            {
                const SpeedFinding sample = robotSpeedAt(trajectory, rates, t0 + (t1 - t0) * k / kSamples);
                if (sample.speed > peak.speed)
                    peak = sample;
            }
            return peak;
        }

        bool strictlyInside(const Box2 &box, const WorldBounds &bounds)
        {
            return box.min.x() > bounds.xmin() && box.min.y() > bounds.ymin() && box.max.x() < bounds.xmax() &&
                   box.max.y() < bounds.ymax();
        }

        using Report = std::function<void(double, const std::string &, std::string)>;

        // Reports, per pair, the first instant a robot centre is faster than maxSpeed (px/s). Stops, after one
        // report, once the budget is spent.
        void checkSpeeds(const std::vector<Track> &tracks, double maxSpeed, const Report &report, WorkBudget &budget)
        {
            for (const Track &track : tracks)
            {
                const PairTrajectory &trajectory = track.trajectory;
                for (std::size_t k = 1; k <= trajectory.segmentCount(); ++k)
                {
                    const SegmentRates rates = ratesOfSegment(trajectory, k);
                    const double t0 = trajectory.waypoints()[k - 1][0], t1 = trajectory.waypoints()[k][0];
                    if (const auto fast = firstTooFast(trajectory, rates, t0, t1, maxSpeed, budget))
                    {
                        if (!fast->verified)
                        {
                            report(fast->time, track.name,
                                   unverifiedText(track.name, "for its speed", fast->time, budget));
                            return;
                        }
                        const SpeedFinding peak = sampledPeak(trajectory, rates, t0, t1, *fast);
                        report(fast->time, track.name,
                               track.name + " robot " + fast->robot + " is faster than robot.max_speed " +
                                   num(maxSpeed) + " px/s from t=" + num(fast->time) + " (robot " + peak.robot +
                                   " reaches " + num(peak.speed, 6) + " px/s at t=" + num(peak.time, 6) + ")");
                        break;
                    }
                }
            }
        }

        // Reports the first contact of each pair with the world bounds, with each obstacle and with each other
        // pair, on the union of all pairs' waypoint times.
        // Stops, after one report, once the budget is spent.
        void checkContacts(const Scenario &scenario, const std::vector<Piece> &pieces, const std::vector<Track> &tracks,
                           const Report &report, WorkBudget &budget)
        {
            std::vector<double> grid;
            for (const Track &track : tracks)
                for (const Waypoint &w : track.trajectory.waypoints())
                    grid.push_back(w[0]);
            std::sort(grid.begin(), grid.end());
            grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
            if (grid.size() == 1)
                grid.push_back(grid.front());

            const double radius = scenario.robot().radius(), width = scenario.stick().width();
            const std::size_t obstacleCount = scenario.obstacles().size();
            const std::size_t n = tracks.size();
            std::vector<bool> boundsReported(n, false);
            std::vector<std::vector<bool>> obstacleReported(n, std::vector<bool>(obstacleCount, false));
            std::vector<std::vector<bool>> pairReported(n, std::vector<bool>(n, false));
            std::vector<double> rate(n);
            for (std::size_t g = 0; g + 1 < grid.size(); ++g)
            {
                const double t0 = grid[g], t1 = grid[g + 1], mid = t0 + 0.5 * (t1 - t0);
                for (std::size_t p = 0; p < n; ++p)
                {
                    const PairTrajectory &trajectory = tracks[p].trajectory;
                    rate[p] = sweepRate(ratesOfSegment(trajectory, segmentAt(trajectory, mid)), radius, width);
                }
                for (std::size_t p = 0; p < n; ++p)
                {
                    const Track &track = tracks[p];
                    const auto solidAt = [&](const Track &which, double t, double grow) {
                        return PairSolid(which.trajectory.poseAt(t), radius, width, grow);
                    };

                    if (!boundsReported[p])
                    {
                        const auto outside = [&](double t, double grow) {
                            return !strictlyInside(solidAt(track, t, grow).bounds(), scenario.bounds());
                        };
                        if (const auto finding = firstContact(t0, t1, rate[p], outside, budget))
                        {
                            if (finding->contact == Contact::Unverified)
                            {
                                report(finding->time, track.name,
                                       unverifiedText(track.name, "against the world bounds", finding->time,
                                                      budget));
                                return;
                            }
                            report(finding->time, track.name,
                                   finding->contact == Contact::Overlap
                                       ? track.name + " is not strictly inside the world bounds at t=" +
                                             num(finding->time)
                                       : contactText(track.name, "the world bounds", *finding));
                            boundsReported[p] = true;
                        }
                    }

                    std::vector<std::optional<Finding>> first(obstacleCount);
                    std::optional<std::pair<std::size_t, double>> unverified;  // obstacle, time
                    for (const Piece &piece : pieces)
                    {
                        if (obstacleReported[p][piece.obstacle])
                            continue;
                        const ObstacleMotion &motion = scenario.obstacles()[piece.obstacle].motion();
                        const auto touches = [&](double t, double grow) {
                            const Vec2 shift = motion.displacementAt(t);
                            const PairSolid solid = solidAt(track, t, grow);
                            return solid.bounds().meets(piece.bounds.shifted(shift)) &&
                                   solid.collides(*piece.geometry,
                                                  planarTransform(piece.position + shift, piece.angle));
                        };
                        const auto finding = firstContact(t0, t1, rate[p] + motion.maxSpeed(), touches, budget);
                        if (finding && finding->contact == Contact::Unverified)
                        {
                            unverified.emplace(piece.obstacle, finding->time);
                            break;
                        }
                        auto &best = first[piece.obstacle];
                        if (finding && (!best || finding->time < best->time))
                            best = finding;
                    }
                    for (std::size_t o = 0; o < obstacleCount; ++o)
                        if (first[o])
                        {
                            report(first[o]->time, track.name,
                                   contactText(track.name, "obstacles[" + std::to_string(o) + "]", *first[o]));
                            obstacleReported[p][o] = true;
                        }
                    if (unverified)
                    {
                        report(unverified->second, track.name,
                               unverifiedText(track.name, "against obstacles[" + std::to_string(unverified->first) + "]",
                                              unverified->second, budget));
                        return;
                    }

                    for (std::size_t q = p + 1; q < n; ++q)
                    {
                        if (pairReported[p][q])
                            continue;
                        const auto touches = [&](double t, double grow) {
                            return solidAt(track, t, grow).collides(solidAt(tracks[q], t, 0.0));
                        };
                        if (const auto finding = firstContact(t0, t1, rate[p] + rate[q], touches, budget))
                        {
                            if (finding->contact == Contact::Unverified)
                            {
                                report(finding->time, track.name,
                                       unverifiedText(track.name, "against " + tracks[q].name, finding->time,
                                                      budget));
                                return;
                            }
                            report(finding->time, track.name, contactText(track.name, tracks[q].name, *finding));
                            pairReported[p][q] = true;
                        }
                    }
                }
            }
        }
    }  // namespace

    struct PlanValidator::ObstacleGeometry
    {
        std::vector<Piece> pieces;
    };

    PlanValidator::PlanValidator(const Scenario &scenario, std::size_t workBudget)
      : scenario_(scenario), workBudget_(workBudget)
    {
        if (workBudget_ == 0)
            throw ModelError("workBudget", "must be at least 1 interval split, got 0");
        auto geometry = std::make_unique<ObstacleGeometry>();
        const auto &obstacles = scenario_.obstacles();
        for (std::size_t k = 0; k < obstacles.size(); ++k)
        {
            const Obstacle &o = obstacles[k];
            switch (o.shape())
            {
                case Obstacle::Shape::Circle:
                {
                    const Vec2 r(o.radius(), o.radius());
                    geometry->pieces.push_back({k, std::make_shared<const fcl::Cylinderd>(o.radius(), kSlabHeight),
                                                o.center(), 0.0, Box2{o.center() - r, o.center() + r}});
                    break;
                }
                case Obstacle::Shape::Rectangle:
                    geometry->pieces.push_back(
                        {k, std::make_shared<const fcl::Boxd>(o.size().x(), o.size().y(), kSlabHeight), o.center(),
                         o.angle(), boxAround(o.outline())});
                    break;
                case Obstacle::Shape::Polygon:
                    for (const std::vector<Vec2> &piece : decomposeSimplePolygon(o.outline()))
                    {
                        Vec2 centroid = Vec2::Zero();
                        for (const Vec2 &p : piece)
                            centroid += p;
                        centroid /= static_cast<double>(piece.size());
                        geometry->pieces.push_back({k, prism(piece, centroid), centroid, 0.0, boxAround(piece)});
                    }
                    break;
            }
        }
        obstacles_ = std::move(geometry);
    }

    PlanValidator::~PlanValidator() = default;

    std::vector<Violation> PlanValidator::validate(const Plan &plan) const
    {
        std::vector<Violation> found;
        const auto report = [&](double time, const std::string &pair, std::string what) {
            found.push_back({time, pair, std::move(what)});
        };

        // The plan as a whole.
        if (plan.format != kFormat)
            report(0.0, "", "format is " + quoted(plan.format) + ", not " + quoted(kFormat));
        if (plan.scenario != scenario_.name())
            report(0.0, "", "the plan is for scenario " + quoted(plan.scenario) + ", not " + quoted(scenario_.name()));
        const bool carriesPaths = plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate;
        if (carriesPaths && plan.pairs.empty())
            report(0.0, "", std::string("status ") + toString(plan.status) + " but the plan has no pairs");

        // Each pair on its own: names, waypoints, start, centre distance, goal.
        const RobotSpec &robot = scenario_.robot();
        const StickSpec &stick = scenario_.stick();
        std::map<std::string, std::size_t> seen;
        std::vector<Track> tracks;
        for (std::size_t p = 0; p < plan.pairs.size(); ++p)
        {
            const PlanPair &pair = plan.pairs[p];
            const std::string &name = pair.name;
            const auto spec = std::find_if(scenario_.pairs().begin(), scenario_.pairs().end(),
                                           [&](const PairSpec &s) { return s.name() == name; });
            if (spec == scenario_.pairs().end())
            {
                report(0.0, name,
                       "pairs[" + std::to_string(p) + "] is " + quoted(name) + ", not a pair of the scenario");
                continue;
            }
            if (!seen.emplace(name, p).second)
            {
                report(0.0, name, name + " appears more than once (pairs[" + std::to_string(seen[name]) +
                                      "] and pairs[" + std::to_string(p) + "])");
                continue;
            }
            const auto &w = pair.waypoints;
            if (w.empty())
            {
                report(0.0, name, name + " has no waypoints");
                continue;
            }
            bool wellFormed = true;
            for (std::size_t k = 0; k < w.size() && wellFormed; ++k)
            {
                for (double v : w[k])
                    if (!std::isfinite(v))
                    {
                        report(0.0, name, name + " waypoint " + std::to_string(k) + " holds a non-finite number");
                        wellFormed = false;
                        break;
                    }
                if (wellFormed && k > 0 && !(w[k][0] > w[k - 1][0]))
                {
                    report(w[k][0], name, name + " waypoint " + std::to_string(k) + " has t=" + num(w[k][0]) +
                                              ", not after t=" + num(w[k - 1][0]) +
                                              " (times must strictly increase)");
                    wellFormed = false;
                }
            }
            if (!wellFormed)
                continue;
            if (w.front()[0] != 0.0)
            {
                report(w.front()[0], name, name + " starts at t=" + num(w.front()[0]) + ", not at t=0");
                continue;
            }
            Track track{name, PairTrajectory(w)};

            const Vec2 startI(w.front()[1], w.front()[2]), startJ(w.front()[3], w.front()[4]);
            const PairPlacement &start = spec->start();
            if ((startI - start.i).norm() > kStartTolerance || (startJ - start.j).norm() > kStartTolerance)
                report(0.0, name, name + " does not begin at its start: robots at " + point(startI) + " and " +
                                      point(startJ) + " instead of " + point(start.i) + " and " + point(start.j));
            bool separationKept = true;
            for (std::size_t k = 0; k < w.size(); ++k)
            {
                const double separation = track.trajectory.poseAtWaypoint(k).separation;
                if (std::abs(separation - stick.length()) > stick.tolerance() + kRoundingSlack)
                {
                    separationKept = false;
                    report(w[k][0], name, name + " has its centres " + num(separation) + " px apart at waypoint " +
                                              std::to_string(k) + " (t=" + num(w[k][0]) + "), not within " +
                                              num(stick.tolerance()) + " px of stick.length " +
                                              num(stick.length()));
                    break;
                }
            }
            if (plan.status == PlanStatus::Exact)
                if (const auto miss = endMiss(*spec, w.back(), scenario_.goalTolerance()))
                    report(w.back()[0], name,
                           name + " ends with its robots " + num(miss->robotI) + " and " + num(miss->robotJ) +
                               " px from their goals, more than goal_tolerance " + num(scenario_.goalTolerance()) +
                               ", but the status is exact");
            if (separationKept)
                tracks.push_back(std::move(track));
        }
        if (carriesPaths)
            for (const PairSpec &spec : scenario_.pairs())
                if (seen.count(spec.name()) == 0)
                    report(0.0, spec.name(), spec.name() + " is missing from the plan");

        WorkBudget budget(workBudget_);
        checkSpeeds(tracks, robot.maxSpeed(), report, budget);
        if (!budget.exhausted())
            checkContacts(scenario_, obstacles_->pieces, tracks, report, budget);

        std::stable_sort(found.begin(), found.end(),
                         [](const Violation &a, const Violation &b) { return a.time < b.time; });
        return found;
    }

    std::vector<GoalMiss> PlanValidator::goalMisses(const Plan &plan) const
    {
        std::vector<GoalMiss> misses;
        for (const PlanPair &pair : plan.pairs)
        {
            const auto spec = std::find_if(scenario_.pairs().begin(), scenario_.pairs().end(),
                                           [&](const PairSpec &s) { return s.name() == pair.name; });
            if (spec == scenario_.pairs().end() || pair.waypoints.empty())
                continue;
            if (const auto miss = endMiss(*spec, pair.waypoints.back(), scenario_.goalTolerance()))
                misses.push_back(*miss);
        }
        return misses;
    }
}  // namespace twinmcs
