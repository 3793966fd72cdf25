// The retiming's sweep test and its memo (Retiming.h): the fast paths answer as the definition does,
// and a memo shared by several paths changes nothing.

#include "PlanningFixtures.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/Retiming.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

using namespace junction::planners;

namespace
{
    /** The definition: every pair of grown sample footprints, each motion sampled alone. */
    bool sweepsMeetByDefinition(const FootprintMotion &a, const FootprintMotion &b, double maxStep)
    {
        const std::vector<FootprintMotion> ma{a}, mb{b};
        const SweepSamples sa(ma, maxStep), sb(mb, maxStep);
        for (unsigned k = 0; k <= sa.steps(); ++k)
            for (unsigned l = 0; l <= sb.steps(); ++l)
                if (overlaps(sa.footprint(0, k), sb.footprint(0, l)))
                    return true;
        return false;
    }

    /** A lattice-like move: up to 6 long, heading within 0.6 of its direction; or standing. */
    FootprintMotion randomMotion(std::mt19937_64 &rng, Vec2 near)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double dir = 2.0 * std::numbers::pi * u(rng);
        const double len = u(rng) < 0.25 ? 0.0 : 6.0 * u(rng);
        const double th0 = dir + 1.2 * (u(rng) - 0.5);
        const double th1 = u(rng) < 0.3 ? th0 : dir + 1.2 * (u(rng) - 0.5);
        const Pose from{near.x + 8.0 * (u(rng) - 0.5), near.y + 8.0 * (u(rng) - 0.5), normalizeAngle(th0)};
        const Pose to{from.x + len * std::cos(dir), from.y + len * std::sin(dir),
                      normalizeAngle(len > 0.0 ? th1 : th0)};
        return {from, to, 3.2, 0.8};
    }

    std::vector<RobotTrajectory> retimedWith(const Scenario &s, const CompositePoses &steps, RetimingMemo *memo)
    {
        return retimeTrajectories(s.robots, steps, 0.1, memo);
    }

    bool sameWaypoints(const std::vector<RobotTrajectory> &a, const std::vector<RobotTrajectory> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            if (a[i].waypoints.size() != b[i].waypoints.size())
                return false;
            for (std::size_t k = 0; k < a[i].waypoints.size(); ++k)
            {
                const Waypoint &p = a[i].waypoints[k], &q = b[i].waypoints[k];
                if (p.t != q.t || p.pose.x != q.pose.x || p.pose.y != q.pose.y || p.pose.theta != q.pose.theta)
                    return false;
            }
        }
        return true;
    }

    /** Two composite paths of s's robots that share their first moves. */
    std::pair<CompositePoses, CompositePoses> twoCrossPaths(const Scenario &s)
    {
        // Four robots through the cross, on two different composite paths that share their first moves.
        CompositePoses first, second;
        std::vector<Pose> at;
        for (const RobotSpec &r : s.robots)
            at.push_back(r.start);
        auto towards = [](const Pose &p, const Pose &goal, double d)
        {
            const double dx = goal.x - p.x, dy = goal.y - p.y, len = std::hypot(dx, dy);
            if (len <= d)
                return goal;
            return Pose{p.x + d * dx / len, p.y + d * dy / len, p.theta};
        };
        // first: each robot drives all the way, 4 m at a time, before the next one starts;
        // second: the first robot's first three moves, then everybody together 3 m at a time.
        first.push_back(at);
        second.push_back(at);
        std::vector<Pose> a = at, b = at;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            for (int move = 0; move < 15; ++move)
            {
                a[i] = towards(a[i], s.robots[i].goal, 4.0);
                first.push_back(a);
                if (i == 0 && move < 3)
                {
                    b[i] = a[i];
                    second.push_back(b);
                }
            }
        for (int round = 0; round < 30; ++round)
        {
            bool moved = false;
            for (std::size_t i = 0; i < s.robots.size(); ++i)
            {
                const Pose next = towards(b[i], s.robots[i].goal, 3.0);
                moved = moved || next.x != b[i].x || next.y != b[i].y;
                b[i] = next;
            }
            if (!moved)
                break;
            second.push_back(b);
        }
        return {first, second};
    }
} // namespace

TEST_CASE("the retiming's sweep test answers as every pair of sampled footprints does", "[retiming]")
{
    std::mt19937_64 rng(11);
    std::size_t meet = 0;
    const int pairs = 1500;
    for (int n = 0; n < pairs; ++n)
    {
        const FootprintMotion a = randomMotion(rng, {0.0, 0.0});
        const FootprintMotion b = randomMotion(rng, {0.0, 0.0});
        const bool expected = sweepsMeetByDefinition(a, b, 0.1);
        INFO("pair " << n);
        REQUIRE(sweepsMayMeet(a, b, 0.1) == expected);
        REQUIRE(sweepsMayMeet(b, a, 0.1) == expected);
        meet += expected ? 1 : 0;
    }
    // Both answers are common, so both kinds of fast path are exercised.
    CHECK(meet > pairs / 5);
    CHECK(meet < pairs * 4 / 5);
    CHECK_THROWS(sweepsMayMeet(randomMotion(rng, {0.0, 0.0}), randomMotion(rng, {0.0, 0.0}), 0.0));
}

TEST_CASE("a retiming memo shared by several paths gives what each path gives alone", "[retiming]")
{
    const Scenario s = junction::test::crossScenario(4);
    const auto [first, second] = twoCrossPaths(s);
    const auto aloneFirst = retimedWith(s, first, nullptr);
    const auto aloneSecond = retimedWith(s, second, nullptr);
    RetimingMemo memo;
    CHECK(sameWaypoints(retimedWith(s, first, &memo), aloneFirst));
    CHECK(sameWaypoints(retimedWith(s, second, &memo), aloneSecond));
    CHECK(sameWaypoints(retimedWith(s, first, &memo), aloneFirst));
    // Other robots (longer footprints) empty the memo rather than reuse its sweeps.
    Scenario longer = s;
    for (RobotSpec &r : longer.robots)
        r.length += 1.0;
    CHECK(sameWaypoints(retimeTrajectories(longer.robots, first, 0.1, &memo),
                        retimeTrajectories(longer.robots, first, 0.1, nullptr)));
    // Somebody waits for somebody: the paths are not trivially apart.
    bool waited = false;
    const auto sync = buildTrajectories(s.robots, first);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        waited = waited || aloneFirst[i].arrival() > aloneFirst[i].pathLength() / s.robots[i].maxSpeed + 1e-9;
    CHECK(waited);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        CHECK(aloneFirst[i].arrival() <= sync[i].arrival() + 1e-9);
}

TEST_CASE("retimed arrival bounds never exceed the retimed arrivals", "[retiming]")
{
    const Scenario s = junction::test::crossScenario(4);
    const auto [first, second] = twoCrossPaths(s);
    // And paths where a random half of the robots move 2.5 m towards their goals at each step.
    std::vector<CompositePoses> paths{first, second};
    std::mt19937_64 rng(5);
    for (int n = 0; n < 20; ++n)
    {
        CompositePoses steps;
        std::vector<Pose> at;
        for (const RobotSpec &r : s.robots)
            at.push_back(r.start);
        steps.push_back(at);
        for (int k = 0; k < 40; ++k)
        {
            bool moved = false;
            for (std::size_t i = 0; i < at.size(); ++i)
                if (rng() % 2 == 0 && (at[i].x != s.robots[i].goal.x || at[i].y != s.robots[i].goal.y))
                {
                    moved = true;
                    const Pose &goal = s.robots[i].goal;
                    const double dx = goal.x - at[i].x, dy = goal.y - at[i].y, len = std::hypot(dx, dy);
                    at[i] = len <= 2.5 ? goal : Pose{at[i].x + 2.5 * dx / len, at[i].y + 2.5 * dy / len, at[i].theta};
                }
            if (moved)
                steps.push_back(at);
        }
        paths.push_back(steps);
    }
    auto total = [](const std::vector<double> &v)
    {
        double sum = 0.0;
        for (const double x : v)
            sum += x;
        return sum;
    };
    std::size_t tighter = 0, ordered = 0;
    RetimingMemo memo;
    for (const CompositePoses &steps : paths)
    {
        const std::vector<double> alone = retimedArrivalBounds(s.robots, steps, 0.1);
        const std::vector<double> before = retimedArrivalBounds(s.robots, steps, 0.1, &memo); // others' tests
        const std::vector<RobotTrajectory> retimed = retimeTrajectories(s.robots, steps, 0.1, &memo);
        const std::vector<double> after = retimedArrivalBounds(s.robots, steps, 0.1, &memo); // its own too
        double freeFlow = 0.0;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
        {
            const double arrival = retimed[i].arrival(), slack = 1e-9 * (1.0 + arrival);
            CHECK(alone[i] <= arrival + slack);
            CHECK(before[i] <= arrival + slack);
            CHECK(after[i] <= arrival + slack);
            freeFlow += retimed[i].pathLength() / s.robots[i].maxSpeed;
        }
        CHECK(total(after) >= total(alone) - 1e-9);
        ordered += total(alone) > freeFlow + 1e-6 ? 1 : 0;
        tighter += total(after) > total(alone) + 1e-6 ? 1 : 0;
    }
    // The bounds are not only the free-flow times: orders make robots wait in them, and the memo's
    // tests add orders.
    CHECK(ordered > paths.size() / 2);
    CHECK(tighter > 0);
    CHECK_THROWS(retimedArrivalBounds(s.robots, {{s.robots[0].start}}, 0.1));
}
