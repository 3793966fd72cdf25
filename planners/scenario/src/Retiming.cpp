#include "junction/planners/scenario/Retiming.h"

#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace junction::planners
{
    namespace
    {
        constexpr double never = std::numeric_limits<double>::infinity();

        struct Box2
        {
            double xlo, ylo, xhi, yhi;
        };

        struct Drive
        {
            std::size_t step; // 1-based index of the composite step
            Pose from, to;
            double duration; // at the robot's maximum speed
            double start = 0.0, end = 0.0;
        };

        /** An item of a robot's life: a drive (drive >= 0) or standing at a pose between drive
            `before` (-1: from time zero) and drive `after` (-1: forever). Its interval of step
            indices is [lo, hi] in doubled units: drive k is the point 2k - 1, standing from the end
            of step a to the start of step b + 1 is [2a, 2b]. */
        struct Item
        {
            long drive = -1, before = -1, after = -1;
            Vec2 a, b;     // the centre's segment (a == b when standing)
            Pose from, to; // the poses (from == to when standing)
            long lo = 0, hi = 0;
        };

        /** Squared distance between the segments pq and rs. */
        double segmentDistance2(Vec2 p, Vec2 q, Vec2 r, Vec2 s)
        {
            auto pointSeg = [](Vec2 x, Vec2 a, Vec2 b)
            {
                const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
                double t = l2 > 0.0 ? ((x.x - a.x) * dx + (x.y - a.y) * dy) / l2 : 0.0;
                t = std::clamp(t, 0.0, 1.0);
                const double ex = x.x - a.x - t * dx, ey = x.y - a.y - t * dy;
                return ex * ex + ey * ey;
            };
            const auto cross = [](Vec2 o, Vec2 a, Vec2 b)
            { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
            const double d1 = cross(p, q, r), d2 = cross(p, q, s), d3 = cross(r, s, p), d4 = cross(r, s, q);
            if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
                return 0.0; // proper crossing
            return std::min({pointSeg(p, r, s), pointSeg(q, r, s), pointSeg(r, p, q), pointSeg(s, p, q)});
        }

        /** An item's sweep as the grown footprints of SweepSamples (corners and centres, made once):
            every footprint of the item at any instant lies inside one of them. */
        struct Sweep
        {
            std::vector<std::array<Vec2, 4>> corners;
            std::vector<Vec2> centres;
            double reach = 0.0; // half diagonal of the grown footprints
        };

        Sweep sweepOf(const FootprintMotion &motion, double maxStep)
        {
            const std::vector<FootprintMotion> motions{motion};
            const SweepSamples samples(motions, maxStep);
            Sweep out;
            out.reach = samples.grownReach(0);
            const bool still =
                motion.from.x == motion.to.x && motion.from.y == motion.to.y && motion.from.theta == motion.to.theta;
            for (unsigned k = 0; k <= (still ? 0u : samples.steps()); ++k)
            {
                const OrientedBox box = samples.footprint(0, k);
                out.corners.push_back(corners(box));
                out.centres.push_back({box.pose.x, box.pose.y});
            }
            return out;
        }

        /** Separating-axis test of two convex quadrilaterals: true when their interiors overlap. */
        bool quadsOverlap(const std::array<Vec2, 4> &p, const std::array<Vec2, 4> &q)
        {
            for (const auto *shape : {&p, &q})
                for (std::size_t e = 0; e < 4; ++e)
                {
                    const Vec2 a = (*shape)[e], b = (*shape)[(e + 1) % 4];
                    const Vec2 axis{a.y - b.y, b.x - a.x};
                    double pLo = INFINITY, pHi = -INFINITY, qLo = INFINITY, qHi = -INFINITY;
                    for (std::size_t k = 0; k < 4; ++k)
                    {
                        const double u = p[k].x * axis.x + p[k].y * axis.y;
                        const double v = q[k].x * axis.x + q[k].y * axis.y;
                        pLo = std::min(pLo, u), pHi = std::max(pHi, u);
                        qLo = std::min(qLo, v), qHi = std::max(qHi, v);
                    }
                    if (pHi <= qLo || qHi <= pLo)
                        return false;
                }
            return true;
        }

        /** Conservative: false only when no footprint of one sweep at any instant overlaps one of
            the other at any instant. */
        bool sweepsMeet(const Sweep &a, const Sweep &b)
        {
            const double reach = a.reach + b.reach;
            for (std::size_t k = 0; k < a.centres.size(); ++k)
                for (std::size_t l = 0; l < b.centres.size(); ++l)
                {
                    const double dx = a.centres[k].x - b.centres[l].x, dy = a.centres[k].y - b.centres[l].y;
                    if (dx * dx + dy * dy < reach * reach && quadsOverlap(a.corners[k], b.corners[l]))
                        return true;
                }
            return false;
        }

        std::size_t findRoot(std::vector<std::size_t> &parent, std::size_t x)
        {
            while (parent[x] != x)
                x = parent[x] = parent[parent[x]];
            return x;
        }

        /** One precedence into a drive: its start (or end, for a standing item it begins) is at least
            the source event: drive `source`'s start or end of another robot. */
        struct Precedence
        {
            std::size_t source;
            bool sourceEnd;
            bool targetEnd;
        };
    } // namespace

    std::vector<RobotTrajectory> retimeTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                    double maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("retiming: max_step must be positive");
        const std::size_t n = robots.size();
        std::vector<RobotTrajectory> out = startTrajectories(robots, steps, "retiming");

        // Drives (numbered globally) and items per robot.
        std::vector<Drive> drives;
        std::vector<std::size_t> owner;
        std::vector<std::vector<Item>> items(n);
        std::vector<double> reach(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            reach[i] = halfDiagonal(robots[i].length, robots[i].width);
            Item standing;
            standing.a = standing.b = {steps[0][i].x, steps[0][i].y};
            standing.from = standing.to = steps[0][i];
            standing.lo = 0;
            for (std::size_t k = 1; k < steps.size(); ++k)
            {
                const Pose &p = steps[k - 1][i], &q = steps[k][i];
                if (p.x == q.x && p.y == q.y && p.theta == q.theta)
                    continue;
                const long d = static_cast<long>(drives.size());
                const double len = std::hypot(q.x - p.x, q.y - p.y);
                drives.push_back({k, p, q, len / robots[i].maxSpeed});
                owner.push_back(i);
                standing.hi = 2 * static_cast<long>(k) - 2;
                standing.after = d;
                items[i].push_back(standing);
                Item drive;
                drive.drive = d;
                drive.a = {p.x, p.y};
                drive.b = {q.x, q.y};
                drive.from = p;
                drive.to = q;
                drive.lo = drive.hi = 2 * static_cast<long>(k) - 1;
                items[i].push_back(drive);
                standing = Item{};
                standing.before = d;
                standing.a = standing.b = {q.x, q.y};
                standing.from = standing.to = q;
                standing.lo = 2 * static_cast<long>(k);
            }
            standing.hi = std::numeric_limits<long>::max();
            items[i].push_back(standing);
        }

        // Precedences and synchronized groups from every pair of items of two robots.
        std::vector<std::size_t> group(drives.size());
        std::iota(group.begin(), group.end(), 0);
        std::vector<std::vector<Precedence>> into(drives.size());
        auto box = [&](std::size_t i)
        {
            Box2 b{never, never, -never, -never};
            for (const Item &it : items[i])
                for (const Vec2 &v : {it.a, it.b})
                    b = {std::min(b.xlo, v.x - reach[i]), std::min(b.ylo, v.y - reach[i]),
                         std::max(b.xhi, v.x + reach[i]), std::max(b.yhi, v.y + reach[i])};
            return b;
        };
        std::vector<Box2> boxes;
        for (std::size_t i = 0; i < n; ++i)
            boxes.push_back(box(i));
        // The sampled sweeps, made on first use: most pairs of items are told apart by their discs.
        std::vector<std::vector<std::optional<Sweep>>> sweeps(n);
        for (std::size_t i = 0; i < n; ++i)
            sweeps[i].resize(items[i].size());
        auto sweep = [&](std::size_t i, const Item &item) -> const Sweep &
        {
            auto &slot = sweeps[i][static_cast<std::size_t>(&item - items[i].data())];
            if (!slot)
                slot = sweepOf({item.from, item.to, robots[i].length, robots[i].width}, maxStep);
            return *slot;
        };
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
            {
                const Box2 &bi = boxes[i], &bj = boxes[j];
                if (bi.xhi < bj.xlo || bj.xhi < bi.xlo || bi.yhi < bj.ylo || bj.yhi < bi.ylo)
                    continue;
                const double apart = reach[i] + reach[j];
                for (const Item &x : items[i])
                    for (const Item &y : items[j])
                    {
                        // Boxes of the two capsules first: most pairs are far apart.
                        if (std::min(x.a.x, x.b.x) - apart > std::max(y.a.x, y.b.x) ||
                            std::max(x.a.x, x.b.x) + apart < std::min(y.a.x, y.b.x) ||
                            std::min(x.a.y, x.b.y) - apart > std::max(y.a.y, y.b.y) ||
                            std::max(x.a.y, x.b.y) + apart < std::min(y.a.y, y.b.y) ||
                            segmentDistance2(x.a, x.b, y.a, y.b) > apart * apart ||
                            !sweepsMeet(sweep(i, x), sweep(j, y)))
                            continue;
                        if (x.lo <= y.hi && y.lo <= x.hi) // overlapping in step index
                        {
                            if (x.drive >= 0 && y.drive >= 0) // two drives of one step
                            {
                                const std::size_t a = findRoot(group, static_cast<std::size_t>(x.drive));
                                const std::size_t b = findRoot(group, static_cast<std::size_t>(y.drive));
                                group[std::max(a, b)] = std::min(a, b);
                            }
                            continue; // a standing robot: apart for any timing (synchronized checks)
                        }
                        const Item &first = x.hi < y.lo ? x : y;
                        const Item &second = x.hi < y.lo ? y : x;
                        // first ends: its drive's end, or (standing) the start of the drive after it;
                        // second starts: its drive's start, or (standing) the end of the drive before it.
                        const long source = first.drive >= 0 ? first.drive : first.after;
                        const long target = second.drive >= 0 ? second.drive : second.before;
                        if (source < 0 || target < 0)
                            continue; // standing forever is never first, standing from time zero never second
                        const Precedence p{static_cast<std::size_t>(source), first.drive >= 0, second.drive < 0};
                        if (drives[p.source].step == drives[static_cast<std::size_t>(target)].step)
                        {
                            const std::size_t a = findRoot(group, p.source);
                            const std::size_t b = findRoot(group, static_cast<std::size_t>(target));
                            group[std::max(a, b)] = std::min(a, b);
                        }
                        else
                            into[static_cast<std::size_t>(target)].push_back(p);
                    }
            }

        // Earliest events, step by step: precedences only come from earlier steps.
        std::vector<long> previous(drives.size(), -1); // the robot's drive before
        {
            std::vector<long> last(n, -1);
            for (std::size_t d = 0; d < drives.size(); ++d) // drives of one robot are in step order
            {
                previous[d] = last[owner[d]];
                last[owner[d]] = static_cast<long>(d);
            }
        }
        std::vector<std::size_t> order(drives.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return drives[a].step < drives[b].step; });
        std::vector<double> groupDuration(drives.size(), 0.0), groupStart(drives.size(), 0.0);
        for (std::size_t a = 0; a < order.size();)
        {
            std::size_t b = a;
            while (b < order.size() && drives[order[b]].step == drives[order[a]].step)
                ++b;
            for (std::size_t k = a; k < b; ++k)
            {
                const std::size_t root = findRoot(group, order[k]);
                groupDuration[root] = 0.0;
                groupStart[root] = 0.0;
            }
            for (std::size_t k = a; k < b; ++k)
            {
                const std::size_t root = findRoot(group, order[k]);
                groupDuration[root] = std::max(groupDuration[root], drives[order[k]].duration);
            }
            for (std::size_t k = a; k < b; ++k)
            {
                const std::size_t d = order[k], root = findRoot(group, d);
                double start = previous[d] >= 0 ? drives[static_cast<std::size_t>(previous[d])].end : 0.0;
                for (const Precedence &p : into[d])
                {
                    const Drive &s = drives[p.source];
                    const double event = p.sourceEnd ? s.end : s.start;
                    start = std::max(start, p.targetEnd ? event - groupDuration[root] : event);
                }
                groupStart[root] = std::max(groupStart[root], start);
            }
            for (std::size_t k = a; k < b; ++k)
            {
                const std::size_t d = order[k], root = findRoot(group, d);
                drives[d].start = groupStart[root];
                drives[d].end = groupStart[root] + groupDuration[root];
            }
            a = b;
        }

        for (std::size_t d = 0; d < drives.size(); ++d)
        {
            auto &w = out[owner[d]].waypoints;
            if (drives[d].start > w.back().t)
                w.push_back({drives[d].start, drives[d].from});
            w.push_back({drives[d].end, drives[d].to});
        }
        return out;
    }
} // namespace junction::planners
