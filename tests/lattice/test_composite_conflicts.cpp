// CompositeConflicts: the conflict cache holds any number of robots the key can pack (a 100-robot
// grid failed at 64 before), and its answers equal the uncached check.

#include "junction/planners/lattice/CompositeConflicts.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace junction::planners;

TEST_CASE("composite conflicts: 100 robots, cached answers equal the sweep's", "[composite]")
{
    // Robot k drives east along y = 2k (lanes 2 apart: 0.8-wide footprints never touch), motion 0 a
    // step forward, motion 1 a step forward and 1.5 to the side (into the next lane).
    std::vector<RobotMotionTable> robots;
    for (int k = 0; k < 100; ++k)
    {
        const double y = 2.0 * k;
        RobotMotionTable t;
        t.reach = 0.5 * std::hypot(3.2, 0.8);
        t.motions.push_back({{0, y, 0}, {4, y, 0}});
        t.motions.push_back({{0, y, 0}, {4, y + 1.5, 0}});
        robots.push_back(t);
    }
    CompositeConflicts conflicts(robots, 0.1);
    REQUIRE(conflicts.robotCount() == 100);
    for (int pass = 0; pass < 2; ++pass) // the second pass is answered from the cache
    {
        CHECK_FALSE(conflicts.conflict(98, 0, 99, 0));
        CHECK(conflicts.conflict(98, 1, 99, 0));
        CHECK(conflicts.conflict(99, 0, 98, 1));
        CHECK_FALSE(conflicts.conflict(0, 1, 99, 1));
    }
    CHECK(conflicts.stats().cacheHits >= 2);
}

TEST_CASE("composite conflicts: refuses a resolution that is not positive", "[composite]")
{
    CHECK_THROWS_WITH(CompositeConflicts({}, 0.0), Catch::Contains("maxStep must be positive"));
}

namespace
{
    /** 60 robots on a 40 x 40 square, each with 8 random motions of up to 6 long (some of them waits). */
    std::vector<RobotMotionTable> crowd(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> at(0.0, 40.0), step(-6.0, 6.0), turn(-1.0, 1.0);
        std::vector<RobotMotionTable> robots;
        for (int k = 0; k < 60; ++k)
        {
            RobotMotionTable t;
            t.reach = 0.5 * std::hypot(3.2, 0.8);
            for (int m = 0; m < 8; ++m)
            {
                const Pose from{at(rng), at(rng), turn(rng)};
                const Pose to = m == 0 ? from : Pose{from.x + step(rng), from.y + step(rng), from.theta + turn(rng)};
                t.motions.push_back({from, to});
            }
            robots.push_back(t);
        }
        return robots;
    }

    /** One of the 8 motions per robot, at random: a composite step of the crowd. */
    std::vector<std::uint32_t> someStep(std::mt19937 &rng, std::size_t robots)
    {
        std::uniform_int_distribution<std::uint32_t> pick(0, 7);
        std::vector<std::uint32_t> motions(robots);
        for (auto &m : motions)
            m = pick(rng);
        return motions;
    }
} // namespace

TEST_CASE("composite conflicts: the broad phase leaves out only pairs that cannot conflict", "[composite]")
{
    // Against all N(N-1)/2 pairs on a fresh cache: every conflicting pair is a candidate, the
    // candidates come in (i, j) order, and the first conflict and the narrow checks asked are the same.
    std::mt19937 rng(7);
    const std::vector<RobotMotionTable> robots = crowd(rng);
    std::size_t conflicting = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        const std::vector<std::uint32_t> motions = someStep(rng, robots.size());
        CompositeConflicts all(robots, 0.1), broad(robots, 0.1);
        std::vector<CompositeConflicts::RobotPair> everyConflict, candidates;
        for (std::size_t i = 0; i < robots.size(); ++i)
            for (std::size_t j = i + 1; j < robots.size(); ++j)
                if (all.conflict(i, motions[i], j, motions[j]))
                    everyConflict.push_back((CompositeConflicts::RobotPair(i) << 32) | j);
        broad.candidatePairs(motions.data(), candidates);
        REQUIRE(std::is_sorted(candidates.begin(), candidates.end()));
        REQUIRE(std::adjacent_find(candidates.begin(), candidates.end()) == candidates.end());
        for (const auto p : everyConflict)
            REQUIRE(std::binary_search(candidates.begin(), candidates.end(), p));
        for (const auto p : candidates)
            broad.conflict(CompositeConflicts::first(p), motions[CompositeConflicts::first(p)],
                           CompositeConflicts::second(p), motions[CompositeConflicts::second(p)]);
        CHECK(broad.stats().narrowChecks == all.stats().narrowChecks);
        CHECK(broad.stats().pairsSkipped + candidates.size() == robots.size() * (robots.size() - 1) / 2);
        conflicting += everyConflict.size();
    }
    CHECK(conflicting > 200); // the crowd is dense enough to test something
}

TEST_CASE("composite conflicts: StepPairs finds the first conflict as a full scan does, robot by robot", "[composite]")
{
    // dRRT*'s resolution: while some pair conflicts, change one of its robots' motion; StepPairs must
    // name the pair a scan of all pairs in (i, j) order names, every time.
    std::mt19937 rng(11);
    const std::vector<RobotMotionTable> robots = crowd(rng);
    std::uniform_int_distribution<std::uint32_t> pick(0, 7);
    std::size_t rounds = 0;
    for (int trial = 0; trial < 50; ++trial)
    {
        std::vector<std::uint32_t> motions = someStep(rng, robots.size());
        CompositeConflicts scan(robots, 0.1), broad(robots, 0.1);
        StepPairs pairs(broad, motions.data());
        for (int round = 0; round < 40; ++round, ++rounds)
        {
            std::size_t i = 0, j = 0, si = 0, sj = 0;
            bool found = false;
            for (std::size_t a = 0; a < robots.size() && !found; ++a)
                for (std::size_t b = a + 1; b < robots.size() && !found; ++b)
                    if (scan.conflict(a, motions[a], b, motions[b]))
                    {
                        si = a;
                        sj = b;
                        found = true;
                    }
            REQUIRE(pairs.firstConflict(i, j) == found);
            if (!found)
                break;
            REQUIRE(i == si);
            REQUIRE(j == sj);
            const std::size_t loser = round % 2 == 0 ? i : j;
            motions[loser] = (motions[loser] + 1 + pick(rng) % 7) % 8;
            pairs.changed(loser);
        }
    }
    CHECK(rounds > 200);
}
