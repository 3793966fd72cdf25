// `junction generate grid`: the road-network generator is deterministic, places every robot on a lane
// with its own goal slot, refuses what the grid cannot hold, and wrote the built-in grids.

#include "CommandRunner.h"
#include "junction/planners/scenario/GridScenario.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

using namespace junction::planners;
using junction::test::slurp;

TEST_CASE("grid generator: same options same text, another seed other routes", "[scenario][grid]")
{
    GridOptions o;
    o.rows = 2;
    o.cols = 3;
    o.robots = 30;
    o.seed = 5;
    CHECK(gridScenarioText(o) == gridScenarioText(o));
    GridOptions other = o;
    other.seed = 6;
    CHECK(gridScenarioText(other) != gridScenarioText(o));
}

TEST_CASE("grid generator: map, queues and goal slots", "[scenario][grid]")
{
    GridOptions o;
    o.rows = 2;
    o.cols = 3;
    o.robots = 40;
    const Scenario s = parseScenario(gridScenarioText(o), "grid");
    CHECK(s.name == "grid-2x3-40");
    // 55 from each edge to the outer road centres, crosses 60 apart.
    CHECK(s.map.width == 2 * 55 + 2 * 60);
    CHECK(s.map.height == 2 * 55 + 60);
    CHECK(s.map.obstacles.size() == 4 * 3);
    REQUIRE(s.robots.size() == 40);
    const ObstacleMap map(s.map);
    std::set<std::pair<double, double>> goals;
    for (const RobotSpec &r : s.robots)
    {
        INFO("robot " << r.id);
        CHECK(map.isValid(r.footprint(r.start)));
        CHECK(map.isValid(r.footprint(r.goal)));
        CHECK(goals.insert({r.goal.x, r.goal.y}).second);
        // Starts and goals lie on a lane centre, 3 from a road centre, heading along the lane.
        const bool alongX = std::abs(std::sin(r.start.theta)) < 1e-6;
        const double across = alongX ? r.start.y : r.start.x;
        const double fromRoad = std::fmod(across - 55.0 + 600.0, 60.0);
        CHECK((std::abs(fromRoad - 3.0) < 1e-9 || std::abs(fromRoad - 57.0) < 1e-9));
        // The reference starts along the start heading and ends along the goal heading.
        REQUIRE(r.reference.size() >= 2);
        const Vec2 a = r.reference[0], b = r.reference[1];
        CHECK(std::abs(angleDifference(std::atan2(b.y - a.y, b.x - a.x), r.start.theta)) < 1e-6);
        const Vec2 y = r.reference[r.reference.size() - 2], z = r.reference.back();
        CHECK(std::abs(angleDifference(std::atan2(z.y - y.y, z.x - y.x), r.goal.theta)) < 1e-6);
    }
}

TEST_CASE("grid generator: refuses what the grid cannot hold, naming the option", "[scenario][grid]")
{
    GridOptions o;
    o.rows = 0;
    CHECK_THROWS_WITH(gridScenarioText(o), "rows: must be between 1 and 8, got 0");
    o.rows = 2;
    o.cols = 2;
    o.robots = gridCapacity(2, 2) + 1;
    CHECK_THROWS_WITH(gridScenarioText(o), "robots: must be between 1 and 96, got 97");
}

TEST_CASE("grid generator: the built-in grids are its output", "[scenario][grid]")
{
    for (const auto &[rows, cols, robots] : {std::tuple{2, 2, 16}, std::tuple{2, 2, 48}, std::tuple{3, 3, 100}})
    {
        GridOptions o;
        o.rows = rows;
        o.cols = cols;
        o.robots = robots;
        const std::string name =
            "grid-" + std::to_string(rows) + "x" + std::to_string(cols) + "-" + std::to_string(robots);
        INFO(name);
        CHECK(slurp(scenarioDirectory() + "/" + name + ".yaml") == gridScenarioText(o));
        CHECK(resolveScenario(name).robots.size() == static_cast<std::size_t>(robots));
    }
}
