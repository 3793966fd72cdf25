#include "junction/planners/ReferencePlanner.h"

#include "junction/framework/Rng.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace junction::planners
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** Sampling resolution of every footprint sweep here (FootprintSweep.h guarantee). */
        constexpr double sweepStep = 0.05;
        /** Spacing of the vertices the raw planner path is cut into before shortcutting. */
        constexpr double cutSpacing = 1.0;
        /** Smallest corner radius tried when rounding corners. */
        constexpr double smallestRadius = 0.25;

        std::uint32_t toOmplSeed(std::uint64_t seed)
        {
            const auto s = static_cast<std::uint32_t>(mixSeed(seed) >> 32);
            return s == 0 ? 1u : s;
        }

        double direction(Vec2 a, Vec2 b)
        {
            return std::atan2(b.y - a.y, b.x - a.x);
        }

        double dist(Vec2 a, Vec2 b)
        {
            return std::hypot(b.x - a.x, b.y - a.y);
        }

        /** Thrown when one robot's planning has used up its footprint samples. */
        struct WorkExhausted
        {
        };

        /** Footprint samples (map checks) left for one robot: a deterministic bound on the work, which
            counts what is done, never time. */
        struct SweepBudget
        {
            std::uint64_t left;
            bool exhausted = false;

            void spend(std::uint64_t samples)
            {
                if (samples > left)
                {
                    exhausted = true;
                    throw WorkExhausted{};
                }
                left -= samples;
            }
        };

        /** The rectangle RRT-Connect samples in. */
        struct Region
        {
            double xlo, ylo, xhi, yhi;

            double area() const
            {
                return (xhi - xlo) * (yhi - ylo);
            }
        };

        /** The footprint semantics of a reference: along each segment the heading is the segment's
            direction; at a vertex the robot turns on the spot (shorter arc) to the next direction;
            it starts with `startHeading` and ends with `goalHeading`. */
        class PolylineChecker
        {
        public:
            /** Every sweep draws its samples from `work`, shared by all the attempts for one robot. */
            PolylineChecker(const ObstacleMap &map, double length, double width, SweepBudget &work)
              : map_(map)
              , length_(length)
              , width_(width)
              , work_(work)
            {
            }

            bool turnValid(Vec2 p, double from, double to) const
            {
                return sweep({{p.x, p.y, from}, {p.x, p.y, to}, length_, width_});
            }

            bool segmentValid(Vec2 a, Vec2 b) const
            {
                const double h = direction(a, b);
                return sweep({{a.x, a.y, h}, {b.x, b.y, h}, length_, width_});
            }

            /** Turn at points[0] from `incoming`, then every segment and turn, then the turn to `outgoing`. */
            bool valid(const std::vector<Vec2> &points, double incoming, double outgoing) const
            {
                double heading = incoming;
                for (std::size_t i = 0; i + 1 < points.size(); ++i)
                {
                    const double h = direction(points[i], points[i + 1]);
                    if (!turnValid(points[i], heading, h) || !segmentValid(points[i], points[i + 1]))
                        return false;
                    heading = h;
                }
                return turnValid(points.back(), heading, outgoing);
            }

        private:
            bool sweep(const FootprintMotion &motion) const
            {
                work_.spend(sampleSteps({motion}, sweepStep) + 1);
                return motionValidOnMap(map_, motion, sweepStep);
            }

            const ObstacleMap &map_;
            double length_;
            double width_;
            SweepBudget &work_;
        };

        /** Uniform sampling of the plane from a locally seeded RNG: OMPL's default samplers draw
            their seeds from one process-wide sequence, so their streams depend on what ran before. */
        class SeededPlaneSampler : public ob::StateSampler
        {
        public:
            SeededPlaneSampler(const ob::StateSpace *space, std::uint32_t seed)
              : ob::StateSampler(space)
            {
                rng_.setLocalSeed(seed);
            }

            void sampleUniform(ob::State *state) override
            {
                const auto &b = space_->as<ob::RealVectorStateSpace>()->getBounds();
                double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
                for (int i = 0; i < 2; ++i)
                    v[i] = rng_.uniformReal(b.low[i], b.high[i]);
            }

            void sampleUniformNear(ob::State *state, const ob::State *near, double distance) override
            {
                const auto &b = space_->as<ob::RealVectorStateSpace>()->getBounds();
                double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
                const double *n = near->as<ob::RealVectorStateSpace::StateType>()->values;
                for (int i = 0; i < 2; ++i)
                    v[i] = std::clamp(n[i] + rng_.uniformReal(-distance, distance), b.low[i], b.high[i]);
            }

            void sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) override
            {
                const auto &b = space_->as<ob::RealVectorStateSpace>()->getBounds();
                double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
                const double *m = mean->as<ob::RealVectorStateSpace::StateType>()->values;
                for (int i = 0; i < 2; ++i)
                    v[i] = std::clamp(rng_.gaussian(m[i], stdDev), b.low[i], b.high[i]);
            }
        };

        /** RRT-Connect with its RNG locally seeded (RRTConnect::rng_ is protected) and linear nearest
            neighbours (GNAT's pivot selection has an RNG of its own). */
        class SeededRRTConnect : public og::RRTConnect
        {
        public:
            SeededRRTConnect(const ob::SpaceInformationPtr &si, std::uint32_t seed)
              : og::RRTConnect(si)
            {
                rng_.setLocalSeed(seed);
                setNearestNeighbors<ompl::NearestNeighborsLinear>();
            }
        };

        Vec2 pointOf(const ob::State *state)
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1]};
        }

        /** A straight motion of the plane is valid when the footprint heading along it sweeps free. */
        class AlignedSweepValidator : public ob::MotionValidator
        {
        public:
            AlignedSweepValidator(const ob::SpaceInformationPtr &si, const PolylineChecker &checker)
              : ob::MotionValidator(si)
              , checker_(checker)
            {
            }

            // A used-up budget makes every motion invalid (the termination condition then stops the
            // planner), so that WorkExhausted never unwinds through OMPL.
            bool checkMotion(const ob::State *s1, const ob::State *s2) const override
            {
                bool ok = false;
                try
                {
                    ok = si_->isValid(s2) && checker_.segmentValid(pointOf(s1), pointOf(s2));
                }
                catch (const WorkExhausted &)
                {
                }
                ok ? ++valid_ : ++invalid_;
                return ok;
            }

            bool checkMotion(const ob::State *s1, const ob::State *s2,
                             std::pair<ob::State *, double> &lastValid) const override
            {
                if (checkMotion(s1, s2))
                    return true;
                try
                {
                    return lastValidFraction(s1, s2, lastValid);
                }
                catch (const WorkExhausted &)
                {
                    lastValid.second = 0.0;
                    if (lastValid.first != nullptr)
                        si_->copyState(lastValid.first, s1);
                    return false;
                }
            }

        private:
            bool lastValidFraction(const ob::State *s1, const ob::State *s2,
                                   std::pair<ob::State *, double> &lastValid) const
            {
                // Bisect for the last valid fraction, as coarse as the sweep resolution.
                double lo = 0.0, hi = 1.0;
                const double length = dist(pointOf(s1), pointOf(s2));
                ob::State *mid = si_->allocState();
                while ((hi - lo) * length > sweepStep)
                {
                    const double t = 0.5 * (lo + hi);
                    si_->getStateSpace()->interpolate(s1, s2, t, mid);
                    (checker_.segmentValid(pointOf(s1), pointOf(mid)) ? lo : hi) = t;
                }
                si_->freeState(mid);
                if (lastValid.first != nullptr)
                    si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
                lastValid.second = lo;
                return false;
            }

            const PolylineChecker &checker_;
        };

        /** Greedy shortcut: from each kept vertex jump to the farthest later vertex reachable by one
            valid segment (turn included). Deterministic, unlike OMPL's randomized PathSimplifier.
            Empty when even the next vertex is unreachable. */
        std::vector<Vec2> shortcut(const PolylineChecker &checker, const std::vector<Vec2> &points, double startHeading,
                                   double goalHeading)
        {
            std::vector<Vec2> kept{points.front()};
            double heading = startHeading;
            std::size_t i = 0;
            const std::size_t last = points.size() - 1;
            while (i < last)
            {
                std::size_t j = last;
                auto reachable = [&](std::size_t k)
                {
                    const double h = direction(points[i], points[k]);
                    return checker.turnValid(points[i], heading, h) && checker.segmentValid(points[i], points[k]) &&
                           (k != last || checker.turnValid(points[k], h, goalHeading));
                };
                while (j > i && !reachable(j))
                    --j;
                if (j == i)
                    return {};
                heading = direction(points[i], points[j]);
                kept.push_back(points[j]);
                i = j;
            }
            return kept;
        }

        /** Rounds each interior corner with the largest circular arc (radius maxRadius, halved down to
            smallestRadius) that fits in half of both adjacent segments and sweeps free; a corner where
            none does stays sharp. Arcs are sampled every <= spacing. */
        /** Thrown when a reference would hold more than maxPoints points. */
        struct TooManyPoints
        {
        };

        std::vector<Vec2> roundCorners(const PolylineChecker &checker, const std::vector<Vec2> &corners,
                                       double maxRadius, double spacing, std::size_t maxPoints)
        {
            std::vector<Vec2> out{corners.front()};
            for (std::size_t i = 1; i + 1 < corners.size(); ++i)
            {
                const Vec2 p0 = corners[i - 1], p1 = corners[i], p2 = corners[i + 1];
                const double a0 = direction(p0, p1), a1 = direction(p1, p2);
                const double turn = angleDifference(a0, a1);
                std::vector<Vec2> arc;
                for (double r = maxRadius; r >= smallestRadius && std::abs(turn) > 1e-9; r *= 0.5)
                {
                    const double tangent = r * std::tan(0.5 * std::abs(turn));
                    if (tangent > 0.5 * dist(p0, p1) || tangent > 0.5 * dist(p1, p2))
                        continue;
                    const Vec2 t0{p1.x - tangent * std::cos(a0), p1.y - tangent * std::sin(a0)};
                    const double side = turn > 0.0 ? 1.0 : -1.0; // centre left of a left turn
                    const Vec2 c{t0.x - side * r * std::sin(a0), t0.y + side * r * std::cos(a0)};
                    const double begin = std::atan2(t0.y - c.y, t0.x - c.x);
                    const double steps = std::ceil(r * std::abs(turn) / spacing);
                    if (steps + static_cast<double>(out.size()) > static_cast<double>(maxPoints))
                        throw TooManyPoints{};
                    const auto n = std::max(1, static_cast<int>(steps));
                    std::vector<Vec2> candidate;
                    for (int k = 0; k <= n; ++k)
                    {
                        const double ang = begin + turn * k / n;
                        candidate.push_back({c.x + r * std::cos(ang), c.y + r * std::sin(ang)});
                    }
                    if (checker.valid(candidate, a0, a1))
                    {
                        arc = std::move(candidate);
                        break;
                    }
                }
                if (arc.empty())
                    arc.push_back(p1);
                out.insert(out.end(), arc.begin(), arc.end());
            }
            out.push_back(corners.back());
            return out;
        }

        std::vector<Vec2> planWithMargin(const ObstacleMap &map, const RobotSpec &robot, std::uint64_t seed,
                                         const ReferencePlannerSettings &settings, double margin, const Region &region,
                                         SweepBudget &work)
        {
            const PolylineChecker checker(map, robot.length + 2.0 * margin, robot.width + 2.0 * margin, work);
            const Vec2 start{robot.start.x, robot.start.y}, goal{robot.goal.x, robot.goal.y};
            if (!checker.turnValid(start, robot.start.theta, robot.start.theta) ||
                !checker.turnValid(goal, robot.goal.theta, robot.goal.theta))
                return {};

            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, region.xlo);
            bounds.setLow(1, region.ylo);
            bounds.setHigh(0, region.xhi);
            bounds.setHigh(1, region.yhi);
            space->setBounds(bounds);
            auto samplerCount = std::make_shared<std::uint64_t>(0);
            space->setStateSamplerAllocator(
                [seed, samplerCount](const ob::StateSpace *s) {
                    return std::make_shared<SeededPlaneSampler>(s,
                                                                toOmplSeed(deriveSeed(seed, {1, (*samplerCount)++})));
                });
            auto si = std::make_shared<ob::SpaceInformation>(space);
            // A vertex needs a free square of the footprint's width: necessary for any heading.
            const double side = robot.width + 2.0 * margin;
            si->setStateValidityChecker(
                [&map, &work, side](const ob::State *s)
                {
                    if (work.left == 0)
                        return false;
                    --work.left;
                    return map.isValid({{pointOf(s).x, pointOf(s).y, 0.0}, side, side});
                });
            si->setMotionValidator(std::make_shared<AlignedSweepValidator>(si, checker));
            si->setup();

            // Leave the start and reach the goal straight along their headings, so that the corners
            // at both ends can be rounded like the others.
            auto lead = [&](Vec2 p, double heading, double sign)
            {
                for (double d : {robot.length, 0.5 * robot.length})
                {
                    const Vec2 q{p.x + sign * d * std::cos(heading), p.y + sign * d * std::sin(heading)};
                    if (sign > 0.0 ? checker.segmentValid(p, q) : checker.segmentValid(q, p))
                        return q;
                }
                return p;
            };
            const Vec2 leadIn = lead(start, robot.start.theta, 1.0);
            const Vec2 leadOut = lead(goal, robot.goal.theta, -1.0);
            ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
            from[0] = leadIn.x;
            from[1] = leadIn.y;
            to[0] = leadOut.x;
            to[1] = leadOut.y;
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(from, to);
            SeededRRTConnect planner(si, toOmplSeed(deriveSeed(seed, {2})));
            planner.setProblemDefinition(pdef);
            ob::IterationTerminationCondition iterations(settings.iterations);
            planner.solve(ob::plannerOrTerminationCondition(
                iterations, ob::PlannerTerminationCondition([&work] { return work.exhausted || work.left == 0; })));
            if (work.exhausted || work.left == 0)
                throw WorkExhausted{};
            if (!pdef->hasExactSolution())
                return {};

            // Cut the path into short pieces so that the shortcut has vertices to choose from.
            const auto &states = pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
            std::vector<Vec2> cut{leadIn};
            for (std::size_t i = 0; i + 1 < states.size(); ++i)
            {
                const Vec2 a = pointOf(states[i]), b = pointOf(states[i + 1]);
                const auto n = std::max(1, static_cast<int>(std::ceil(dist(a, b) / cutSpacing)));
                for (int k = 1; k <= n; ++k)
                    cut.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
            }
            cut.back() = leadOut;
            const std::vector<Vec2> middle = shortcut(checker, cut, robot.start.theta, robot.goal.theta);
            if (middle.empty())
                return {};
            std::vector<Vec2> corners{start};
            for (const Vec2 &p : middle)
                if (dist(corners.back(), p) > 1e-9)
                    corners.push_back(p);
            if (dist(corners.back(), goal) > 1e-9)
                corners.push_back(goal);
            std::vector<Vec2> points =
                roundCorners(checker, corners, settings.cornerRadius, settings.spacing, settings.maxPoints);
            if (!checker.valid(points, robot.start.theta, robot.goal.theta))
                return {};
            return points;
        }

        /** A reference_* setting, checked against its range (the loader has checked it already when
            the scenario came from a file; this covers scenarios built in code). */
        double plannerNumber(const Scenario &s, const std::string &key, double fallback)
        {
            const auto it = s.planner.find(key);
            if (it == s.planner.end())
                return fallback;
            const PlannerSettingRange *range = referenceSettingRange(key);
            if (const std::string wrong = checkPlannerSetting(*range, it->second); !wrong.empty())
                throw ScenarioError(s.source + ": field 'planner." + key + "': " + wrong);
            return std::stod(it->second);
        }
    } // namespace

    ReferencePlannerSettings referencePlannerSettings(const Scenario &scenario)
    {
        ReferencePlannerSettings s;
        // The ranges (referenceSettingRanges) make every cast below exact.
        s.cornerRadius = plannerNumber(scenario, "reference_corner_radius", s.cornerRadius);
        s.iterations = static_cast<unsigned>(plannerNumber(scenario, "reference_iterations", s.iterations));
        s.margin = plannerNumber(scenario, "reference_margin", s.margin);
        s.spacing = plannerNumber(scenario, "reference_spacing", s.spacing);
        s.seed = static_cast<std::uint64_t>(plannerNumber(scenario, "reference_seed", 1.0));
        s.attempts = static_cast<unsigned>(plannerNumber(scenario, "reference_attempts", s.attempts));
        return s;
    }

    std::vector<Vec2> planReference(const ObstacleMap &map, const RobotSpec &robot, std::uint64_t seed,
                                    const ReferencePlannerSettings &settings, std::string *why)
    {
        const Region whole{0.0, 0.0, map.map().width, map.map().height};
        // On a map far larger than the robot's start and goal, plan first in the region around them
        // (the whole map only when that fails), so that the work follows the robot's trip, not the map.
        const double pad = std::max(
            {20.0, 4.0 * robot.length, 0.5 * std::hypot(robot.goal.x - robot.start.x, robot.goal.y - robot.start.y)});
        const Region near{std::max(0.0, std::min(robot.start.x, robot.goal.x) - pad),
                          std::max(0.0, std::min(robot.start.y, robot.goal.y) - pad),
                          std::min(whole.xhi, std::max(robot.start.x, robot.goal.x) + pad),
                          std::min(whole.yhi, std::max(robot.start.y, robot.goal.y) + pad)};
        std::vector<Region> regions{whole};
        if (whole.area() > 16.0 * near.area())
            regions.insert(regions.begin(), near);

        SweepBudget work{settings.maxSweepSamples};
        std::vector<Vec2> points;
        try
        {
            for (const Region &region : regions)
            {
                // The shortest of several independently seeded attempts: one RRT-Connect path can wander.
                double best = std::numeric_limits<double>::infinity();
                for (double margin : {settings.margin, 0.0})
                {
                    for (unsigned attempt = 0; attempt < settings.attempts; ++attempt)
                    {
                        std::vector<Vec2> candidate =
                            planWithMargin(map, robot, deriveSeed(seed, {3, attempt}), settings, margin, region, work);
                        double length = 0.0;
                        for (std::size_t i = 1; i < candidate.size(); ++i)
                            length += dist(candidate[i - 1], candidate[i]);
                        if (!candidate.empty() && length < best)
                        {
                            best = length;
                            points = std::move(candidate);
                        }
                    }
                    if (!points.empty() || settings.margin == 0.0)
                        break;
                }
                if (!points.empty())
                    break;
            }
        }
        catch (const WorkExhausted &)
        {
            if (why != nullptr)
                *why = "the reference planner gave up for robot '" + robot.id + "' after " +
                       std::to_string(settings.maxSweepSamples) +
                       " footprint checks (its work bound; give a reference, or a smaller map)";
            return {};
        }
        catch (const TooManyPoints &)
        {
            if (why != nullptr)
                *why = "the reference of robot '" + robot.id + "' would have more than " +
                       std::to_string(settings.maxPoints) + " points (raise planner.reference_spacing)";
            return {};
        }
        if (points.empty())
        {
            if (why != nullptr)
                *why = "the reference planner found no path for robot '" + robot.id + "' within " +
                       std::to_string(settings.iterations) +
                       " iterations (give one, or raise planner.reference_iterations)";
            return points;
        }
        std::vector<Vec2> unique{points.front()};
        for (const Vec2 &p : points)
            if (dist(unique.back(), p) > 1e-9)
                unique.push_back(p);
        unique.back() = {robot.goal.x, robot.goal.y};
        return unique;
    }

    ReferenceSource referencePlanner()
    {
        return [](const Scenario &scenario, const ObstacleMap &map, std::size_t i, std::string &why)
        {
            const ReferencePlannerSettings settings = referencePlannerSettings(scenario);
            const RobotSpec &robot = scenario.robots[i];
            const std::uint64_t seed = deriveSeed(settings.seed, {hashName(scenario.name), hashName(robot.id)});
            return planReference(map, robot, seed, settings, &why);
        };
    }
} // namespace junction::planners
