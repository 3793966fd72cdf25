// CompositeConflicts: the conflict cache holds any number of robots the key can pack (a 100-robot
// grid failed at 64 before), and its answers equal the uncached check.

#include "junction/planners/lattice/CompositeConflicts.h"

#include <catch2/catch.hpp>
#include <cmath>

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
