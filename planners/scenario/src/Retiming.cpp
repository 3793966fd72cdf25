#include "junction/planners/scenario/Retiming.h"

#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>

namespace junction::planners
{
    namespace retiming_detail // named: RetimingMemo::Tables holds its types (an anonymous one warns)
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
            std::uint32_t sweep = 0; // its sweep in the memo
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

        /** An item's sweep as the grown footprints of SweepSamples: every footprint of the item at
            any instant lies inside one of them. The centres move on the segment from -> to; the
            corners (which need the heading) are made on first use, as most samples of a sweep are
            too far from the other sweep to need them. */
        struct Sweep
        {
            FootprintMotion motion;
            unsigned steps = 0;
            double grow = 0.0;
            double reach = 0.0; // half diagonal of the grown footprints
            double turn = 0.0;  // heading change along the shorter arc
            /** A sample: its centre, and its corners once made. One allocation per sweep. */
            struct Sample
            {
                explicit Sample(Vec2 c)
                  : centre(c)
                {
                } // the corners are left unset until made
                Vec2 centre;
                bool made = false, headed = false;
                Heading heading;
                std::array<Vec2, 4> corners;
            };
            mutable std::vector<Sample> samples;
            std::array<Vec2, 4> hull; // a rectangle around every grown footprint, along the centre segment
            mutable std::optional<Heading> straight; // every sample's heading (turn 0 only), made once

            /** The samples' centres, made once the hull test has passed (most tests end there). */
            void makeSamples() const
            {
                if (!samples.empty())
                    return;
                const bool still = motion.from.x == motion.to.x && motion.from.y == motion.to.y &&
                                   motion.from.theta == motion.to.theta;
                const std::size_t count = still ? 1 : steps + 1;
                samples.reserve(count);
                for (std::size_t k = 0; k < count; ++k)
                {
                    const double t = static_cast<double>(k) / steps; // poseOnMotion's centre, without the heading
                    samples.emplace_back(Vec2{motion.from.x + t * (motion.to.x - motion.from.x),
                                              motion.from.y + t * (motion.to.y - motion.from.y)});
                }
            }

            Vec2 centre(std::size_t k) const
            {
                return samples[k].centre;
            }

            /** Sample k's heading: corners() takes the cosine and sine of this angle. */
            Heading headingAt(std::size_t k) const
            {
                Sample &sample = samples[k];
                if (!sample.headed)
                {
                    if (turn == 0.0)
                    {
                        // Every sample has the first one's heading: its cosine and sine once.
                        if (!straight)
                            straight = heading(normalizeAngle(motion.from.theta + 0.0 * turn));
                        sample.heading = *straight;
                    }
                    else // poseOnMotion's heading, with the turn computed once
                        sample.heading =
                            heading(normalizeAngle(motion.from.theta + static_cast<double>(k) / steps * turn));
                    sample.headed = true;
                }
                return sample.heading;
            }

            const std::array<Vec2, 4> &cornersAt(std::size_t k) const
            {
                Sample &sample = samples[k];
                if (!sample.made)
                {
                    const Vec2 c = sample.centre;
                    sample.corners = junction::planners::corners(
                        {{c.x, c.y, 0.0}, motion.length + 2.0 * grow, motion.width + 2.0 * grow}, headingAt(k));
                    sample.made = true;
                }
                return sample.corners;
            }
        };

        /** Whether grown footprint k of a overlaps grown footprint l of b: boxAxisGap decides where
            it is clear of 0 by far more than its rounding, overlaps() of the corners elsewhere
            (the same decision either way, Geometry.h). */
        bool samplesOverlap(const Sweep &a, std::size_t k, const Sweep &b, std::size_t l)
        {
            const double gap =
                boxAxisGap(a.centre(k), a.headingAt(k), 0.5 * a.motion.length + a.grow, 0.5 * a.motion.width + a.grow,
                           b.centre(l), b.headingAt(l), 0.5 * b.motion.length + b.grow, 0.5 * b.motion.width + b.grow);
            if (gap > boxAxisGapMargin)
                return false;
            return gap < -boxAxisGapMargin || overlaps(a.cornersAt(k), b.cornersAt(l));
        }

        Sweep sweepOf(const FootprintMotion &motion, double maxStep)
        {
            const SingleSweepSampling sampling = singleSweepSampling(motion, maxStep);
            Sweep out;
            out.motion = motion;
            out.steps = sampling.steps;
            out.grow = sampling.inflation;
            out.reach = sampling.grownReach;

            // The hull, in the frame of the centre segment (u along it, n across): a footprint at
            // heading phi + alpha reaches hl |sin alpha| + hw |cos alpha| across and hl |cos alpha| +
            // hw |sin alpha| along; both change by at most the half diagonal per radian, so over the
            // turn they stay within their larger end value plus half the turn times that.
            const double dx = motion.to.x - motion.from.x, dy = motion.to.y - motion.from.y;
            const double along = std::hypot(dx, dy);
            const double phi = along > 0.0 ? std::atan2(dy, dx) : motion.from.theta;
            const double turn = out.turn = angleDifference(motion.from.theta, motion.to.theta);
            const double hl = 0.5 * motion.length + out.grow, hw = 0.5 * motion.width + out.grow;
            const double a0 = motion.from.theta - phi, a1 = a0 + turn;
            const double slack = 0.5 * std::abs(turn) * std::hypot(hl, hw) + 1e-9; // and rounding
            auto across = [&](double a) { return hl * std::abs(std::sin(a)) + hw * std::abs(std::cos(a)); };
            auto lengthwise = [&](double a) { return hl * std::abs(std::cos(a)) + hw * std::abs(std::sin(a)); };
            const double en = std::max(across(a0), across(a1)) + slack;
            const double eu = std::max(lengthwise(a0), lengthwise(a1)) + slack;
            const Vec2 u{std::cos(phi), std::sin(phi)}, nrm{-u.y, u.x};
            const Vec2 o{motion.from.x, motion.from.y};
            auto at = [&](double su, double sn) {
                return Vec2{o.x + su * u.x + sn * nrm.x, o.y + su * u.y + sn * nrm.y};
            };
            out.hull = {at(-eu, -en), at(along + eu, -en), at(along + eu, en), at(-eu, en)};
            return out;
        }

        /** The samples of `a` whose centre may come within `reach` of a centre of `b`: those within
            it of b's centre segment (every centre of b lies on it; the margin covers rounding).
            Returns the one nearest to that segment (any, when none is near). */
        std::uint32_t nearSamples(const Sweep &a, const Sweep &b, double reach, std::vector<std::uint32_t> &out)
        {
            out.clear();
            const Vec2 from{b.motion.from.x, b.motion.from.y};
            const double dx = b.motion.to.x - from.x, dy = b.motion.to.y - from.y, l2 = dx * dx + dy * dy;
            const double limit = reach * reach * (1.0 + 1e-9) + 1e-9;
            double nearest = limit;
            std::uint32_t best = 0;
            for (std::size_t k = 0; k < a.samples.size(); ++k)
            {
                const Vec2 x = a.centre(k);
                const double t =
                    l2 > 0.0 ? std::clamp(((x.x - from.x) * dx + (x.y - from.y) * dy) / l2, 0.0, 1.0) : 0.0;
                const double ex = x.x - from.x - t * dx, ey = x.y - from.y - t * dy;
                if (ex * ex + ey * ey < limit)
                {
                    out.push_back(static_cast<std::uint32_t>(k));
                    if (ex * ex + ey * ey < nearest)
                    {
                        nearest = ex * ex + ey * ey;
                        best = static_cast<std::uint32_t>(k);
                    }
                }
            }
            return best;
        }

        /** The axes that usually part two sweeps: the normals of their centre segments, or of a
            standing footprint's sides. */
        void partingAxes(const Sweep &s, std::vector<Vec2> &axes)
        {
            const double dx = s.motion.to.x - s.motion.from.x, dy = s.motion.to.y - s.motion.from.y;
            if (dx != 0.0 || dy != 0.0)
                axes.push_back({-dy, dx});
            else
            {
                const std::array<Vec2, 4> &q = s.cornersAt(0);
                axes.push_back({q[1].x - q[0].x, q[1].y - q[0].y});
                axes.push_back({q[2].x - q[1].x, q[2].y - q[1].y});
            }
        }

        /** True when one axis parts every footprint of a's samples `nearA` from every one of b's
            `nearB` by a clear margin: then no pair of them overlaps (the pairwise separating-axis
            test would find a side of its own apart), so the sweeps do not meet. */
        bool separated(const Sweep &a, const std::vector<std::uint32_t> &nearA, const Sweep &b,
                       const std::vector<std::uint32_t> &nearB)
        {
            thread_local std::vector<Vec2> axes;
            axes.clear();
            partingAxes(a, axes);
            partingAxes(b, axes);
            for (const Vec2 axis : axes)
            {
                const double norm = std::sqrt(axis.x * axis.x + axis.y * axis.y);
                // Dividing by norm > 0 keeps the order of the projections: the extremes are divided once.
                auto range = [&](const Sweep &s, const std::vector<std::uint32_t> &near)
                {
                    double lo = INFINITY, hi = -INFINITY;
                    for (const std::uint32_t k : near)
                        for (const Vec2 &c : s.cornersAt(k))
                        {
                            const double u = c.x * axis.x + c.y * axis.y;
                            lo = std::min(lo, u), hi = std::max(hi, u);
                        }
                    return std::pair{lo / norm, hi / norm};
                };
                const auto [aLo, aHi] = range(a, nearA);
                const auto [bLo, bHi] = range(b, nearB);
                constexpr double margin = 1e-9;
                if (aHi < bLo - margin || bHi < aLo - margin)
                    return true;
            }
            return false;
        }

        /** Conservative: false only when no footprint of one sweep at any instant overlaps one of
            the other at any instant. Only sample pairs whose centres are within the two reaches can
            overlap; they are found from each sample's distance to the other centre segment first.
            The answer is whether any such pair overlaps, whatever the order they are tried in. One
            pair goes first, as it decides most sweeps that meet: a's sample nearest to b's
            segment, and b's sample nearest to it. When those overlap, no axis parts the sweeps, so
            `separated` is not needed. */
        bool sweepsMeet(const Sweep &a, const Sweep &b)
        {
            if (!overlaps(a.hull, b.hull))
                return false; // every footprint lies inside its hull
            a.makeSamples();
            b.makeSamples();
            const double reach = a.reach + b.reach;
            thread_local std::vector<std::uint32_t> nearA, nearB;
            const std::uint32_t firstK = nearSamples(a, b, reach, nearA);
            if (nearA.empty())
                return false;
            auto within = [&](std::uint32_t k, std::uint32_t l, double &d2)
            {
                const Vec2 p = a.centre(k), q = b.centre(l);
                const double dx = p.x - q.x, dy = p.y - q.y;
                d2 = dx * dx + dy * dy;
                return d2 < reach * reach;
            };
            // b's sample nearest to a's first, among those within the reaches: every one of them
            // is near a's segment, so in nearB (the slack of nearSamples' limit is far above the
            // rounding), and nearB is needed only when this pair does not overlap.
            double closest = INFINITY, d2;
            std::uint32_t firstL = 0;
            for (std::uint32_t l = 0; l < b.samples.size(); ++l)
                if (within(firstK, l, d2) && d2 < closest)
                {
                    closest = d2;
                    firstL = l;
                }
            const bool tried = closest < INFINITY;
            if (tried && samplesOverlap(a, firstK, b, firstL))
                return true;
            nearSamples(b, a, reach, nearB);
            if (nearB.empty())
                return false;
            if (separated(a, nearA, b, nearB))
                return false;
            for (const std::uint32_t k : nearA)
                for (const std::uint32_t l : nearB)
                    if (within(k, l, d2) && !(tried && k == firstK && l == firstL) && samplesOverlap(a, k, b, l))
                        return true;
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
        /** A robot's item by its exact poses. */
        struct MotionKey
        {
            std::size_t robot;
            std::array<double, 6> poses;
            bool operator==(const MotionKey &o) const
            {
                return robot == o.robot && poses == o.poses;
            }
        };

        struct MotionKeyHash
        {
            std::size_t operator()(const MotionKey &k) const
            {
                std::uint64_t h = 0xcbf29ce484222325ULL ^ k.robot;
                for (const double v : k.poses)
                {
                    std::uint64_t bits;
                    std::memcpy(&bits, &v, sizeof bits);
                    h = (h ^ bits) * 0x100000001b3ULL;
                    h ^= h >> 29;
                }
                return static_cast<std::size_t>(h);
            }
        };

        /** A composite path as the retiming sees it: the drives (numbered globally, in robot then
            step order) and each robot's items in step order, with the boxes its scans test. */
        struct Lives
        {
            std::vector<Drive> drives;
            std::vector<std::size_t> owner;        // robot of each drive
            std::vector<long> previous;            // the same robot's drive before, or -1
            std::vector<std::size_t> order;        // the drives by step (stable)
            std::vector<std::vector<Item>> items;  // per robot
            std::vector<double> reach;             // half diagonal of each robot
            std::vector<Box2> boxes;               // around each robot's centres, grown by its reach
            std::vector<std::vector<Box2>> blocks; // boxes of the centres of `block` consecutive items
            std::vector<std::vector<Box2>> rest;   // per item k: the box of the centres of items k..
        };

        // Each robot's items in blocks of consecutive ones, with the box of their centres: a block
        // whose box is apart from x by more than `apart` holds no item that capsulesMeet would not
        // refuse at its own box test (a block's extremes are some item's), so the scans skip it whole.
        constexpr std::size_t block = 4;

        Lives livesOf(const std::vector<RobotSpec> &robots, const CompositePoses &steps)
        {
            const std::size_t n = robots.size();
            Lives l;
            l.items.resize(n);
            l.reach.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                l.reach[i] = halfDiagonal(robots[i].length, robots[i].width);
                l.items[i].reserve(2 * steps.size() - 1); // at most a drive and a standing per step
                Item standing;
                standing.a = standing.b = {steps[0][i].x, steps[0][i].y};
                standing.from = standing.to = steps[0][i];
                standing.lo = 0;
                for (std::size_t k = 1; k < steps.size(); ++k)
                {
                    const Pose &p = steps[k - 1][i], &q = steps[k][i];
                    if (p.x == q.x && p.y == q.y && p.theta == q.theta)
                        continue;
                    const long d = static_cast<long>(l.drives.size());
                    const double len = std::hypot(q.x - p.x, q.y - p.y);
                    l.drives.push_back({k, p, q, len / robots[i].maxSpeed});
                    l.owner.push_back(i);
                    standing.hi = 2 * static_cast<long>(k) - 2;
                    standing.after = d;
                    l.items[i].push_back(standing);
                    Item drive;
                    drive.drive = d;
                    drive.a = {p.x, p.y};
                    drive.b = {q.x, q.y};
                    drive.from = p;
                    drive.to = q;
                    drive.lo = drive.hi = 2 * static_cast<long>(k) - 1;
                    l.items[i].push_back(drive);
                    standing = Item{};
                    standing.before = d;
                    standing.a = standing.b = {q.x, q.y};
                    standing.from = standing.to = q;
                    standing.lo = 2 * static_cast<long>(k);
                }
                standing.hi = std::numeric_limits<long>::max();
                l.items[i].push_back(standing);
            }
            // b grown to hold the centres of item it
            auto cover = [](const Box2 &b, const Item &it) -> Box2
            {
                return {std::min({b.xlo, it.a.x, it.b.x}), std::min({b.ylo, it.a.y, it.b.y}),
                        std::max({b.xhi, it.a.x, it.b.x}), std::max({b.yhi, it.a.y, it.b.y})};
            };
            l.blocks.resize(n);
            l.rest.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::vector<Item> &items = l.items[i];
                for (std::size_t k = 0; k < items.size(); ++k)
                {
                    if (k % block == 0)
                        l.blocks[i].push_back({never, never, -never, -never});
                    l.blocks[i].back() = cover(l.blocks[i].back(), items[k]);
                }
                l.rest[i].resize(items.size());
                Box2 b{never, never, -never, -never};
                for (std::size_t k = items.size(); k-- > 0;)
                    l.rest[i][k] = b = cover(b, items[k]);
                // All of its centres grown by its reach (a robot has at least one item); rounding is
                // monotone, so this is the box of every centre grown on its own.
                const Box2 &all = l.rest[i].front();
                const double r = l.reach[i];
                l.boxes.push_back({all.xlo - r, all.ylo - r, all.xhi + r, all.yhi + r});
            }
            l.previous.assign(l.drives.size(), -1);
            std::vector<long> last(n, -1);
            for (std::size_t d = 0; d < l.drives.size(); ++d) // drives of one robot are in step order
            {
                l.previous[d] = last[l.owner[d]];
                last[l.owner[d]] = static_cast<long>(d);
            }
            l.order.resize(l.drives.size());
            std::iota(l.order.begin(), l.order.end(), 0);
            std::stable_sort(l.order.begin(), l.order.end(),
                             [&](std::size_t a, std::size_t b) { return l.drives[a].step < l.drives[b].step; });
            return l;
        }

        /** False when the centre segments of x and y are more than `apart` apart (boxes first: most
            pairs are far apart); then their footprints, within `apart` of the segments, never meet. */
        [[gnu::always_inline]] inline bool boxesApart(const Item &x, const Item &y, double apart)
        {
            return std::min(x.a.x, x.b.x) - apart > std::max(y.a.x, y.b.x) ||
                   std::max(x.a.x, x.b.x) + apart < std::min(y.a.x, y.b.x) ||
                   std::min(x.a.y, x.b.y) - apart > std::max(y.a.y, y.b.y) ||
                   std::max(x.a.y, x.b.y) + apart < std::min(y.a.y, y.b.y);
        }
        [[gnu::always_inline]] inline bool capsulesMeet(const Item &x, const Item &y, double apart)
        {
            return !(boxesApart(x, y, apart) || segmentDistance2(x.a, x.b, y.a, y.b) > apart * apart);
        }

        [[gnu::always_inline]] inline bool blockApart(const Item &x, const Box2 &b, double apart)
        {
            return std::min(x.a.x, x.b.x) - apart > b.xhi || std::max(x.a.x, x.b.x) + apart < b.xlo ||
                   std::min(x.a.y, x.b.y) - apart > b.yhi || std::max(x.a.y, x.b.y) + apart < b.ylo;
        }

        /** The scan for the orders: for every two robots p != q whose boxes are not apart and every
            item x of p, with `later` the first item of q after x in step index (never q's first
            item, which starts at step index 0): overlapping(x, p < q, q's items, later, apart), for
            the items of q that overlap x in step index; then after(x, y, p, q, apart) on q's later
            items y in order until it returns true. `apart` is reach(p, q), at most the two robots'
            reaches (their boxes are grown by those); blocks of items whose centres are apart from x
            by more, and all of q's later items when their box is, are skipped: `after` must return
            false for those. */
        template <class Reach, class Overlapping, class After>
        void scanItems(const Lives &l, Reach reach, Overlapping overlapping, After after)
        {
            const std::size_t n = l.items.size();
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = i + 1; j < n; ++j)
                {
                    const Box2 &bi = l.boxes[i], &bj = l.boxes[j];
                    if (bi.xhi < bj.xlo || bj.xhi < bi.xlo || bi.yhi < bj.ylo || bj.yhi < bi.ylo)
                        continue;
                    const double apart = reach(i, j);
                    for (const auto &[p, q] : {std::pair{i, j}, std::pair{j, i}})
                    {
                        const std::vector<Item> &others = l.items[q];
                        std::size_t later = 0; // others[later..] lie after x in step index (both in step order)
                        for (const Item &x : l.items[p])
                        {
                            while (later < others.size() && others[later].lo <= x.hi)
                                ++later;
                            overlapping(x, p == i, others, later, apart);
                            // Every later item apart, as their whole box is: `after` refuses each.
                            if (later < others.size() && blockApart(x, l.rest[q][later], apart))
                                continue;
                            for (std::size_t k = later; k < others.size(); ++k)
                            {
                                if (k % block == 0 && blockApart(x, l.blocks[q][k / block], apart))
                                {
                                    k += block - 1;
                                    continue;
                                }
                                if (after(x, others[k], p, q, apart))
                                    break;
                            }
                        }
                    }
                }
        }

        /** The event of x that a later item waits for: its drive's end, or (standing) the start of
            the drive after it; and the drive of y that waits: y's own (its start), or (standing) the
            drive before it (its end). Standing forever has nothing after it, standing from time zero
            nothing before: -1, and no order. */
        long sourceOf(const Item &x)
        {
            return x.drive >= 0 ? x.drive : x.after;
        }
        long targetOf(const Item &y)
        {
            return y.drive >= 0 ? y.drive : y.before;
        }

        /** Whether the sweeps of two ids meet, by (lower id << 32 | higher id): open addressing with
            linear probing, the memo's most frequent lookup (a node per entry and a division per
            lookup made std::unordered_map cost more than the sweep tests it saved on short paths). */
        class PairMemo
        {
        public:
            /** 1 or 0 as stored, -1 when absent. */
            int find(std::uint64_t key) const
            {
                if (keys_.empty())
                    return -1;
                for (std::size_t i = slot(key);; i = (i + 1) & mask_)
                {
                    if (keys_[i] == key)
                        return values_[i];
                    if (keys_[i] == empty)
                        return -1;
                }
            }

            /** Stores a key that is absent. */
            void insert(std::uint64_t key, bool value)
            {
                if (2 * (used_ + 1) > keys_.size())
                    grow();
                std::size_t i = slot(key);
                while (keys_[i] != empty)
                    i = (i + 1) & mask_;
                keys_[i] = key;
                values_[i] = value ? 1 : 0;
                ++used_;
            }

        private:
            static constexpr std::uint64_t empty = ~std::uint64_t(0); // ids are below 2^32 - 1
            std::size_t slot(std::uint64_t key) const
            {
                return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
            }
            void grow()
            {
                std::vector<std::uint64_t> keys = std::move(keys_);
                std::vector<std::int8_t> values = std::move(values_);
                const std::size_t size = keys.empty() ? 256 : 2 * keys.size();
                keys_.assign(size, empty);
                values_.assign(size, 0);
                mask_ = size - 1;
                shift_ = 64 - static_cast<unsigned>(std::countr_zero(size));
                used_ = 0;
                for (std::size_t i = 0; i < keys.size(); ++i)
                    if (keys[i] != empty)
                        insert(keys[i], values[i] != 0);
            }
            std::vector<std::uint64_t> keys_;
            std::vector<std::int8_t> values_;
            std::size_t used_ = 0, mask_ = 0;
            unsigned shift_ = 64;
        };
    } // namespace retiming_detail

    using namespace retiming_detail;

    struct RetimingMemo::Tables
    {
        std::vector<std::pair<double, double>> robots; // length and width of each robot
        double maxStep = 0.0;
        std::unordered_map<MotionKey, std::uint32_t, MotionKeyHash> ids; // item poses -> sweep
        std::vector<FootprintMotion> motions;                            // by id
        std::deque<std::optional<Sweep>> sweeps;                         // by id, made on first use
        PairMemo meet;                                                   // (lower id, higher id) -> sweeps meet

        /** Whether these tables hold the tests of these robots' footprints at this maxStep. */
        bool fits(const std::vector<RobotSpec> &specs, double step) const
        {
            if (step != maxStep || specs.size() != robots.size())
                return false;
            for (std::size_t i = 0; i < specs.size(); ++i)
                if (robots[i] != std::pair{specs[i].length, specs[i].width})
                    return false;
            return true;
        }

        std::uint32_t id(std::size_t robot, const Pose &from, const Pose &to)
        {
            const MotionKey key{robot, {from.x, from.y, from.theta, to.x, to.y, to.theta}};
            const auto [it, added] = ids.try_emplace(key, static_cast<std::uint32_t>(motions.size()));
            if (added)
            {
                motions.push_back({from, to, robots[robot].first, robots[robot].second});
                sweeps.emplace_back();
            }
            return it->second;
        }

        const Sweep &sweep(std::uint32_t id)
        {
            if (!sweeps[id])
                sweeps[id] = sweepOf(motions[id], maxStep);
            return *sweeps[id];
        }

        /** The id of an item's poses, or -1 when none was made. */
        long known(std::size_t robot, const Pose &from, const Pose &to) const
        {
            const auto found = ids.find({robot, {from.x, from.y, from.theta, to.x, to.y, to.theta}});
            return found == ids.end() ? -1 : static_cast<long>(found->second);
        }

        /** Whether the sweeps of two ids were found to meet (1) or not (0), or are not tested (-1). */
        int known(long a, long b) const
        {
            if (a < 0 || b < 0)
                return -1;
            return meet.find((std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b)));
        }

        bool meets(std::uint32_t a, std::uint32_t b)
        {
            const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            const int found = meet.find(key);
            if (found >= 0)
                return found == 1;
            const bool value = sweepsMeet(sweep(a), sweep(b));
            meet.insert(key, value);
            return value;
        }
    };

    RetimingMemo::RetimingMemo() = default;
    RetimingMemo::~RetimingMemo() = default;
    RetimingMemo::RetimingMemo(RetimingMemo &&) noexcept = default;
    RetimingMemo &RetimingMemo::operator=(RetimingMemo &&) noexcept = default;

    bool sweepsMayMeet(const FootprintMotion &a, const FootprintMotion &b, double maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("retiming: max_step must be positive");
        return sweepsMeet(sweepOf(a, maxStep), sweepOf(b, maxStep));
    }

    std::vector<RobotTrajectory> retimeTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                    double maxStep, RetimingMemo *memo)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("retiming: max_step must be positive");
        RetimingMemo local;
        RetimingMemo &m = memo ? *memo : local;
        if (!m.tables_ || !m.tables_->fits(robots, maxStep))
        {
            m.tables_ = std::make_unique<RetimingMemo::Tables>();
            for (const RobotSpec &r : robots)
                m.tables_->robots.emplace_back(r.length, r.width);
            m.tables_->maxStep = maxStep;
        }
        RetimingMemo::Tables &memoTables = *m.tables_;
        const std::size_t n = robots.size();
        std::vector<RobotTrajectory> out = startTrajectories(robots, steps, "retiming");
        Lives lives = livesOf(robots, steps);
        std::vector<Drive> &drives = lives.drives;

        // Precedences and synchronized groups from every pair of items of two robots.
        std::vector<std::size_t> group(drives.size());
        std::iota(group.begin(), group.end(), 0);
        std::vector<std::vector<Precedence>> into(drives.size());
        // The sampled sweeps, made once per item poses (the memo); most pairs of items are told
        // apart by their discs before the sweeps are compared.
        for (std::size_t i = 0; i < n; ++i)
            for (Item &item : lives.items[i])
                item.sweep = memoTables.id(i, item.from, item.to);
        auto merge = [&](std::size_t x, std::size_t y)
        {
            const std::size_t a = findRoot(group, x), b = findRoot(group, y);
            group[std::max(a, b)] = std::min(a, b);
        };
        auto meet = [&](const Item &x, const Item &y, double apart)
        { return capsulesMeet(x, y, apart) && memoTables.meets(x.sweep, y.sweep); };
        scanItems(
            lives, [&](std::size_t i, std::size_t j) { return lives.reach[i] + lives.reach[j]; },
            [&](const Item &x, bool firstOfPair, const std::vector<Item> &others, std::size_t later, double apart)
            {
                // Overlapping in step index: two drives of one step whose sweeps meet move
                // synchronized; a standing robot is apart for any timing (the planner's
                // synchronized checks).
                if (firstOfPair && x.drive >= 0)
                    for (std::size_t k = later; k-- > 0 && others[k].hi >= x.lo;)
                        if (others[k].drive >= 0 && meet(x, others[k], apart))
                            merge(static_cast<std::size_t>(x.drive), static_cast<std::size_t>(others[k].drive));
            },
            [&](const Item &x, const Item &y, std::size_t, std::size_t, double apart)
            {
                // After x: the first item whose sweep meets x's waits for x. Every later one
                // starts after that one, so its order against x holds already.
                if (!meet(x, y, apart))
                    return false;
                const long source = sourceOf(x), target = targetOf(y);
                if (source >= 0 && target >= 0)
                {
                    const Precedence pr{static_cast<std::size_t>(source), x.drive >= 0, y.drive < 0};
                    if (drives[pr.source].step == drives[static_cast<std::size_t>(target)].step)
                        merge(pr.source, static_cast<std::size_t>(target));
                    else
                        into[static_cast<std::size_t>(target)].push_back(pr);
                }
                return true;
            });
        // Earliest events, step by step: precedences only come from earlier steps.
        const std::vector<long> &previous = lives.previous;
        const std::vector<std::size_t> &order = lives.order;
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
            auto &w = out[lives.owner[d]].waypoints;
            if (drives[d].start > w.back().t)
                w.push_back({drives[d].start, drives[d].from});
            w.push_back({drives[d].end, drives[d].to});
        }
        return out;
    }

    std::vector<double> retimedArrivalBounds(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                             double maxStep, const RetimingMemo *memo)
    {
        const std::size_t n = robots.size();
        (void)startTrajectories(robots, steps, "retiming"); // its checks of the sizes
        const RetimingMemo::Tables *tables = memo ? memo->tables_.get() : nullptr;
        if (tables && !tables->fits(robots, maxStep))
            tables = nullptr; // another memo's tests
        const Lives lives = livesOf(robots, steps);
        std::vector<std::vector<long>> ids(n); // of each item in the memo, or -1
        for (std::size_t i = 0; i < n && tables; ++i)
            for (const Item &item : lives.items[i])
                ids[i].push_back(tables->known(i, item.from, item.to));
        const std::vector<Drive> &drives = lives.drives;
        std::vector<double> inner(n); // each footprint holds the disc of this radius around its centre
        for (std::size_t i = 0; i < n; ++i)
            inner[i] = 0.5 * std::min(robots[i].length, robots[i].width);
        // The orders of retimeTrajectories that are sure without sampling a sweep: x and a later y
        // whose centre segments come closer than the sum of the radii (so that their footprints
        // overlap at some instants and the sweeps meet), or whose sweeps the memo has seen meet. The
        // first y that meets x may be another, earlier one; then this y is ordered after that one,
        // and so after x, anyway (y is never the first item of its robot, which starts at step index
        // 0: nothing is ordered after one standing from time zero). Without the memo, pairs
        // further apart than the radii need no test.
        std::vector<std::vector<Precedence>> into(drives.size());
        auto order = [&](const Item &x, const Item &y)
        {
            const long source = sourceOf(x), target = targetOf(y);
            // Drives of one step would be synchronized: left out, as the groups are.
            if (source >= 0 && target >= 0 &&
                drives[static_cast<std::size_t>(source)].step != drives[static_cast<std::size_t>(target)].step)
                into[static_cast<std::size_t>(target)].push_back(
                    {static_cast<std::size_t>(source), x.drive >= 0, y.drive < 0});
            return true;
        };
        auto sure = [&](double d2, std::size_t p, std::size_t q)
        {
            const double r = inner[p] + inner[q];
            return d2 < r * r * (1.0 - 1e-6);
        };
        auto none = [](const Item &, bool, const std::vector<Item> &, std::size_t, double) {};
        if (tables)
            scanItems(
                lives, [&](std::size_t i, std::size_t j) { return lives.reach[i] + lives.reach[j]; }, none,
                [&](const Item &x, const Item &y, std::size_t p, std::size_t q, double apart)
                {
                    if (boxesApart(x, y, apart))
                        return false; // so is retimeTrajectories' meet() (capsulesMeet)
                    const double d2 = segmentDistance2(x.a, x.b, y.a, y.b);
                    if (d2 > apart * apart)
                        return false;
                    if (sure(d2, p, q) ||
                        tables->known(ids[p][static_cast<std::size_t>(&x - lives.items[p].data())],
                                      ids[q][static_cast<std::size_t>(&y - lives.items[q].data())]) == 1)
                        return order(x, y);
                    return false;
                });
        else
            scanItems(
                lives, [&](std::size_t i, std::size_t j) { return inner[i] + inner[j]; }, none,
                [&](const Item &x, const Item &y, std::size_t p, std::size_t q, double apart)
                {
                    if (boxesApart(x, y, apart) || !sure(segmentDistance2(x.a, x.b, y.a, y.b), p, q))
                        return false;
                    return order(x, y);
                });
        // The earliest events under these orders alone, each drive at its own duration: fewer orders
        // and no synchronized groups make no event later (an order into a drive's end delays that end).
        std::vector<double> start(drives.size()), end(drives.size()), arrival(n, 0.0);
        for (const std::size_t d : lives.order)
        {
            double from = lives.previous[d] >= 0 ? end[static_cast<std::size_t>(lives.previous[d])] : 0.0;
            double until = 0.0;
            for (const Precedence &p : into[d])
            {
                const double event = p.sourceEnd ? end[p.source] : start[p.source];
                if (p.targetEnd)
                    until = std::max(until, event);
                else
                    from = std::max(from, event);
            }
            start[d] = from;
            end[d] = std::max(from + drives[d].duration, until);
            arrival[lives.owner[d]] = end[d]; // the drives by step: a robot's last one comes last
        }
        return arrival;
    }
} // namespace junction::planners
