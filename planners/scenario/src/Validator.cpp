#include "junction/planners/scenario/Validator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <type_traits>

namespace junction::planners
{
    namespace
    {
        struct Box2
        {
            double xlo, ylo, xhi, yhi;
        };

        bool apart(const Box2 &a, const Box2 &b)
        {
            return a.xhi < b.xlo || b.xhi < a.xlo || a.yhi < b.ylo || b.yhi < a.ylo;
        }

        /** How far apart the boxes are on the axis that parts them most (negative when they meet):
            a lower bound on the distance between any point of a and any point of b. */
        double axisGap(const Box2 &a, const Box2 &b)
        {
            return std::max({b.xlo - a.xhi, a.xlo - b.xhi, b.ylo - a.yhi, a.ylo - b.yhi});
        }

        /** A lower bound on the distance between any point of a and any point of b. */
        double boxGap(const Box2 &a, const Box2 &b)
        {
            const double dx = std::max({0.0, b.xlo - a.xhi, a.xlo - b.xhi});
            const double dy = std::max({0.0, b.ylo - a.yhi, a.ylo - b.yhi});
            return std::sqrt(dx * dx + dy * dy);
        }

        Box2 boundsOf(const BoxCorners &c)
        {
            Box2 b{c[0].x, c[0].y, c[0].x, c[0].y};
            for (const Vec2 &v : c)
                b = {std::min(b.xlo, v.x), std::min(b.ylo, v.y), std::max(b.xhi, v.x), std::max(b.yhi, v.y)};
            return b;
        }

        /** The exact gap between two shapes, -1 when they overlap; the smallest gap seen is kept.
            When the gap of their bounding boxes, a lower bound, already satisfies `enough` (the
            check ends there), that bound is returned instead: the exact gap, no smaller, could not
            have changed the smallest either. Most probes that end a check end there. */
        template <class B, class Enough>
        double gapOrContact(const BoxCorners &a, const B &b, const Box2 &boundsOfB, double &smallest, Enough enough)
        {
            if (const double bound = boxGap(boundsOf(a), boundsOfB); enough(bound))
                return bound;
            const double g = gap(a, b);
            if (g >= 0.0)
                smallest = std::min(smallest, g);
            return g;
        }

        constexpr double contactTolerance = 1e-9;
        /** Far above the rounding of the gaps, distances and bounds compared with it. */
        constexpr double boundMargin = 1e-9;

        std::string at(double t)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(3) << t;
            return out.str();
        }

        /** The pose on a trajectory at time t (the contract of Trajectory.h, implemented anew).
            `next` is the first waypoint after t; the times asked never fall, so it only moves on. */
        Pose poseAt(const std::vector<Waypoint> &w, double t, std::size_t &next)
        {
            if (t <= w.front().t)
                return w.front().pose;
            if (t >= w.back().t)
                return w.back().pose;
            while (w[next].t <= t)
                ++next;
            const Waypoint &b = w[next];
            const Waypoint &a = w[next - 1];
            const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
            return {a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
                    a.pose.theta + s * angleDifference(a.pose.theta, b.pose.theta)};
        }

        /** One robot over one interval of the merged timeline: a single linear motion. */
        struct Leg
        {
            Pose from;
            Pose to;
            double rate = 0.0;  // largest speed of any footprint point
            double turn = 0.0;  // largest distance a footprint point moves by the turn
            double sweep = 0.0; // largest distance any footprint point moves

            Pose pose(double s) const
            {
                return {from.x + s * (to.x - from.x), from.y + s * (to.y - from.y),
                        from.theta + s * angleDifference(from.theta, to.theta)};
            }
        };

        struct Robot
        {
            const RobotTrajectory *trajectory;
            const RobotSpec *spec;
            double reach;
        };

        /** Conservative advancement over the local times [0, span] of one interval (local, so that a
            step is never lost to the rounding of a large absolute time): probe(s) returns the exact gap
            at s, or a negative value on a violation; the next instant is gap / rate later. Returns the
            violation's local time, NaN when there is none, or -1 when maxSteps probes could not
            certify the interval (a motion that grazes a shape for long). A zero rate means nothing
            moves: one probe decides. The gap falls by at most rate per time unit, so once it cannot
            fall to `smallest` (the smallest gap seen, which the probes keep) before the interval
            ends, the rest can neither touch nor change that clearance, and is not probed. That test
            may take a tighter `fall` rate (two robots' relative motion) than the steps: the probes
            are then the first ones of the steps' sequence, and the others could not have changed
            the clearance either. When there is no violation, `floor` is left a lower bound on the
            gap at the interval's end. */
        template <class Probe>
        double advance(double span, double rate, double fall, bool skip, double minStep, std::size_t maxSteps,
                       std::size_t &samples, const double &smallest, double &floor, Probe probe)
        {
            double s = 0.0;
            for (std::size_t steps = 0; steps < maxSteps; ++steps)
            {
                ++samples;
                // A lower bound that passes the test below with a margin to spare passes it too.
                auto enough = [&](double bound)
                { return skip && (rate > 0.0 ? bound - fall * (span - s) : bound) - 2.0 * boundMargin > smallest; };
                const double gap = probe(s, enough);
                if (gap < 0.0)
                    return s;
                floor = rate > 0.0 ? gap - fall * (span - s) : gap;
                if (s >= span || rate <= 0.0 || floor - boundMargin > smallest)
                    return std::nan("");
                s = std::min(span, s + std::max(gap / rate, minStep));
            }
            return -1.0;
        }

        /** What one check (a robot against an obstacle or another robot) knows from the intervals
            before: a lower bound on its gap now. The gap falls by at most the rates times the time,
            so while the bound less that fall stays above the smallest gap seen, the check's first
            probe would end it without changing that clearance: the interval is skipped unprobed.
            The double margin covers the rounding of the bound and of that probe's own test. */
        struct Floor
        {
            double gap = -INFINITY;
            bool on = true;

            bool skips(double fall, double smallest)
            {
                if (!on || !(gap - fall - 2.0 * boundMargin > smallest))
                    return false;
                gap -= fall;
                return true;
            }
        };

        /** The closest approach of the centres of two legs, as the offset between them there. */
        Vec2 closestOffset(const Leg &a, const Leg &b)
        {
            const double dx = a.from.x - b.from.x;
            const double dy = a.from.y - b.from.y;
            const double vx = (a.to.x - a.from.x) - (b.to.x - b.from.x);
            const double vy = (a.to.y - a.from.y) - (b.to.y - b.from.y);
            const double vv = vx * vx + vy * vy;
            const double s = vv > 0.0 ? std::clamp(-(dx * vx + dy * vy) / vv, 0.0, 1.0) : 0.0;
            return {dx + s * vx, dy + s * vy};
        }

    } // namespace

    ValidationReport validateTrajectories(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                          const ValidationSettings &settings)
    {
        ValidationReport report;
        auto fail = [&](std::string reason)
        {
            report.valid = false;
            report.reason = std::move(reason);
            return report;
        };
        if (trajectories.size() != scenario.robots.size())
            return fail(std::to_string(trajectories.size()) + " trajectories for " +
                        std::to_string(scenario.robots.size()) + " robots");
        std::map<std::string, const RobotSpec *> specs;
        for (const RobotSpec &r : scenario.robots)
            specs[r.id] = &r;
        std::vector<Robot> robots;
        std::vector<double> times;
        for (const RobotTrajectory &tr : trajectories)
        {
            const auto it = specs.find(tr.id);
            if (it == specs.end())
                return fail("robot " + tr.id + " is not in the scenario");
            const RobotSpec &spec = *it->second;
            specs.erase(it);
            const std::string who = "robot " + tr.id + ": ";
            if (std::abs(tr.length - spec.length) > 1e-9 || std::abs(tr.width - spec.width) > 1e-9 ||
                std::abs(tr.maxSpeed - spec.maxSpeed) > 1e-9)
                return fail(who + "footprint or maximum speed differs from the scenario's");
            const auto &w = tr.waypoints;
            if (w.empty())
                return fail(who + "empty trajectory");
            for (const Waypoint &p : w)
                if (!std::isfinite(p.t) || !std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) ||
                    !std::isfinite(p.pose.theta))
                    return fail(who + "a waypoint is not finite");
            for (std::size_t k = 1; k < w.size(); ++k)
            {
                const double dt = w[k].t - w[k - 1].t;
                if (dt < 0.0)
                    return fail(who + "time goes back at t=" + at(w[k].t));
                const double d = std::hypot(w[k].pose.x - w[k - 1].pose.x, w[k].pose.y - w[k - 1].pose.y);
                if (d > settings.poseTolerance && (dt <= 0.0 || d / dt > spec.maxSpeed * (1.0 + 1e-9)))
                    return fail(who + "faster than its maximum speed " + std::to_string(spec.maxSpeed) +
                                " after t=" + at(w[k - 1].t));
                if (dt <= 0.0 &&
                    std::abs(angleDifference(w[k - 1].pose.theta, w[k].pose.theta)) > settings.poseTolerance)
                    return fail(who + "turns in zero time at t=" + at(w[k].t));
            }
            auto matches = [&](const Pose &p, const Pose &q)
            {
                return std::hypot(p.x - q.x, p.y - q.y) <= settings.poseTolerance &&
                       std::abs(angleDifference(p.theta, q.theta)) <= settings.poseTolerance;
            };
            if (!matches(w.front().pose, spec.start))
                return fail(who + "does not start at its start pose");
            if (!matches(w.back().pose, spec.goal))
                return fail(who + "does not end at its goal pose");
            robots.push_back({&tr, &spec, 0.5 * std::hypot(spec.length, spec.width)});
            for (const Waypoint &p : w)
                times.push_back(p.t);
            report.makespan = std::max(report.makespan, w.back().t);
            report.flowtime += w.back().t;
            report.delay += std::max(0.0, w.back().t - tr.pathLength() / spec.maxSpeed); // >= 0 up to rounding
            report.totalLength += tr.pathLength();
        }
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        if (times.size() == 1)
            times.push_back(times.front()); // a static scene: one interval of zero length

        std::vector<Box2> obstacleBoxes;
        for (const Polygon &poly : scenario.map.obstacles)
        {
            Box2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
            for (const Vec2 &v : poly)
                b = {std::min(b.xlo, v.x), std::min(b.ylo, v.y), std::max(b.xhi, v.x), std::max(b.yhi, v.y)};
            obstacleBoxes.push_back(b);
        }
        const double width = scenario.map.width;
        const double height = scenario.map.height;
        const double horizon = settings.clearanceHorizon;
        const std::size_t n = robots.size();
        // The pairs of robots whose centres ever come within their reaches and the horizon: the
        // boxes of their whole trajectories' centres (every pose between waypoints is inside) are
        // not apart. The others are never measured in any interval.
        std::vector<Box2> whole(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            Box2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
            for (const Waypoint &p : robots[i].trajectory->waypoints)
                b = {std::min(b.xlo, p.pose.x), std::min(b.ylo, p.pose.y), std::max(b.xhi, p.pose.x),
                     std::max(b.yhi, p.pose.y)};
            whole[i] = b;
        }
        std::vector<std::pair<std::size_t, std::size_t>> pairs;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (boxGap(whole[i], whole[j]) < robots[i].reach + robots[j].reach + horizon + boundMargin)
                    pairs.emplace_back(i, j);
        std::vector<Leg> legs(n);
        std::vector<Box2> centreBoxes(n); // per interval: the box of each leg's centre
        // Each check's bound from the intervals before (Floor): most of a plan's checks keep far
        // enough apart over many intervals of the merged timeline to need no probe there.
        const bool skip = settings.skipBoundedProbes;
        std::vector<Floor> borderFloors(n, {-INFINITY, skip}),
            obstacleFloors(n * obstacleBoxes.size(), {-INFINITY, skip}), pairFloors(pairs.size(), {-INFINITY, skip});
        std::vector<std::size_t> next(n, 0); // poseAt's place on each trajectory
        for (std::size_t k = 0; k + 1 < times.size(); ++k)
        {
            const double t0 = times[k];
            const double t1 = times[k + 1];
            const double span = t1 - t0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto &w = robots[i].trajectory->waypoints;
                Leg &leg = legs[i];
                leg.from = k == 0 ? w.front().pose : leg.to; // poseAt(w, t0), found the interval before
                leg.to = poseAt(w, t1, next[i]);
                leg.turn = std::abs(angleDifference(leg.from.theta, leg.to.theta)) * robots[i].reach;
                leg.sweep = std::hypot(leg.to.x - leg.from.x, leg.to.y - leg.from.y) + leg.turn;
                leg.rate = span > 0.0 ? leg.sweep / span : 0.0;
            }
            auto poseAtTime = [&](std::size_t i, double s) { return legs[i].pose(span > 0.0 ? s / span : 0.0); };
            // A violation at local time s, or the cap reached (s < 0): the first one ends validation.
            auto verdict = [&](double s, const std::string &what)
            {
                if (s < 0.0)
                    return fail(what + " for longer than " + std::to_string(settings.maxStepsPerCheck) +
                                " validation steps between t=" + at(t0) + " and t=" + at(t1) + ": cannot be certified");
                return fail(what + " at t=" + at(t0 + s));
            };

            for (std::size_t i = 0; i < n; ++i)
            {
                const RobotSpec &spec = *robots[i].spec;
                const Leg &leg = legs[i];
                const double r = robots[i].reach + horizon;
                const Box2 swept{std::min(leg.from.x, leg.to.x) - r, std::min(leg.from.y, leg.to.y) - r,
                                 std::max(leg.from.x, leg.to.x) + r, std::max(leg.from.y, leg.to.y) + r};
                Floor &border = borderFloors[i];
                const bool nearBorder = swept.xlo < 0.0 || swept.ylo < 0.0 || swept.xhi > width || swept.yhi > height;
                if (nearBorder && !border.skips(leg.sweep, report.minMapClearance))
                {
                    const double bad =
                        advance(span, leg.rate, leg.rate, skip, settings.minTimeStep, settings.maxStepsPerCheck,
                                report.samples, report.minMapClearance, border.gap,
                                [&](double t, auto)
                                {
                                    double gap = INFINITY;
                                    for (const Vec2 &c : corners(spec.footprint(poseAtTime(i, t))))
                                        gap = std::min({gap, c.x, c.y, width - c.x, height - c.y});
                                    report.minMapClearance = std::min(report.minMapClearance, std::max(gap, 0.0));
                                    return gap < -contactTolerance ? -1.0 : std::max(gap, 0.0);
                                });
                    if (!std::isnan(bad))
                        return verdict(bad, bad < 0.0 ? "robot " + spec.id + " grazes the map border"
                                                      : "robot " + spec.id + " leaves the map");
                }
                else if (!nearBorder)
                    border.gap = -INFINITY; // unmeasured, so unbounded
                const Box2 &centres = centreBoxes[i] = {std::min(leg.from.x, leg.to.x), std::min(leg.from.y, leg.to.y),
                                                        std::max(leg.from.x, leg.to.x), std::max(leg.from.y, leg.to.y)};
                for (std::size_t o = 0; o < obstacleBoxes.size(); ++o)
                {
                    Floor &floor = obstacleFloors[i * obstacleBoxes.size() + o];
                    if (floor.skips(leg.sweep, report.minMapClearance))
                        continue;
                    const Box2 &obstacle = obstacleBoxes[o];
                    // The footprint is within its reach of the centres' box: a gap bound for this
                    // interval, so for its end.
                    if (apart(swept, obstacle))
                    {
                        floor.gap = axisGap(centres, obstacle) - robots[i].reach;
                        continue;
                    }
                    // Every gap of this check is at least the bound: above the smallest gap seen, it
                    // can neither be a contact nor change the clearance, so it is not measured.
                    floor.gap = boxGap(centres, obstacle) - robots[i].reach;
                    if (floor.gap - boundMargin > report.minMapClearance)
                        continue;
                    const Polygon &poly = scenario.map.obstacles[o];
                    const double bad =
                        advance(span, leg.rate, leg.rate, skip, settings.minTimeStep, settings.maxStepsPerCheck,
                                report.samples, report.minMapClearance, floor.gap,
                                [&](double t, auto enough)
                                {
                                    return gapOrContact(corners(spec.footprint(poseAtTime(i, t))), poly,
                                                        obstacleBoxes[o], report.minMapClearance, enough);
                                });
                    if (!std::isnan(bad))
                        return verdict(bad, "robot " + spec.id + (bad < 0.0 ? " grazes" : " overlaps") + " obstacle " +
                                                std::to_string(o));
                }
            }
            for (std::size_t p = 0; p < pairs.size(); ++p)
            {
                const auto [i, j] = pairs[p];
                // Their gap falls by at most their relative motion: a point of one moves against a
                // point of the other by the centres' relative displacement and both turns.
                auto relative = [&, i = i, j = j]
                {
                    const Leg &li = legs[i], &lj = legs[j];
                    // (A square root, not hypot: a bound, its rounding far below the margins.)
                    const double dx = (li.to.x - li.from.x) - (lj.to.x - lj.from.x);
                    const double dy = (li.to.y - li.from.y) - (lj.to.y - lj.from.y);
                    return std::sqrt(dx * dx + dy * dy) + li.turn + lj.turn;
                };
                // Most pairs stay far apart: their own motions' sum, cheaper than the relative one,
                // keeps their bound above the smallest gap.
                Floor &floor = pairFloors[p];
                if (floor.gap > -INFINITY && (floor.skips(legs[i].sweep + legs[j].sweep, report.minClearance) ||
                                              floor.skips(relative(), report.minClearance)))
                    continue;
                // Each test below that skips the pair bounds its gap over the interval, so at its end.
                const double reaches = robots[i].reach + robots[j].reach;
                // Centre boxes farther apart on an axis than the reaches and horizon, by a relative
                // margin far above the rounding of closestOffset: its square below would be above
                // `far` too, so the pair is skipped without it.
                const double clear = (reaches + horizon) * (1.0 + 1e-6) + boundMargin;
                const Box2 &ci = centreBoxes[i], &cj = centreBoxes[j];
                const double centresApart = axisGap(ci, cj);
                floor.gap = centresApart - reaches;
                if (centresApart > clear)
                    continue;
                const Vec2 offset = closestOffset(legs[i], legs[j]);
                // Most pairs are far apart: their square alone (rounded by a few 1e-16) tells it.
                const double far = (reaches + horizon) * (reaches + horizon) * (1.0 + 1e-9);
                if (offset.x * offset.x + offset.y * offset.y > far)
                {
                    floor.gap = std::sqrt(offset.x * offset.x + offset.y * offset.y) - reaches;
                    continue;
                }
                const double approach = std::hypot(offset.x, offset.y);
                // The footprints lie within their reaches of their centres: every gap of this
                // check is at least approach - reaches (as for the obstacles above).
                floor.gap = approach - reaches;
                if (approach >= reaches + horizon)
                    continue;
                if (approach - reaches - boundMargin > report.minClearance)
                    continue;
                const RobotSpec &a = *robots[i].spec;
                const RobotSpec &b = *robots[j].spec;
                const double rate = legs[i].rate + legs[j].rate;
                const double bad =
                    advance(span, rate, skip ? (span > 0.0 ? relative() / span : 0.0) : rate, skip,
                            settings.minTimeStep, settings.maxStepsPerCheck, report.samples, report.minClearance,
                            floor.gap, [&, i = i, j = j](double t, auto enough) { // clang < 16: no binding captures
                                const BoxCorners other = corners(b.footprint(poseAtTime(j, t)));
                                return gapOrContact(corners(a.footprint(poseAtTime(i, t))), other, boundsOf(other),
                                                    report.minClearance, enough);
                            });
                if (!std::isnan(bad))
                    return verdict(bad, "robots " + a.id + " and " + b.id + (bad < 0.0 ? " graze" : " overlap"));
            }
        }
        return report;
    }
} // namespace junction::planners
