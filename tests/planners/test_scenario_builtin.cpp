// Every built-in scenario loads, is listed, and has valid starts, goals and references.

#include "QuietOmpl.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <ompl/util/Console.h>
#include <sstream>

using namespace junction::planners;

namespace
{

    /** Footprints along the reference every `step` with the segment heading, plus the start and
        goal poses themselves: all must be valid on the map. Returns the first bad position. */
    std::string firstInvalidReferencePose(const ObstacleMap &map, const RobotSpec &r, double step = 0.05)
    {
        if (!map.isValid(r.footprint(r.start)) || !map.isValid(r.footprint(r.goal)))
            return "start or goal";
        for (std::size_t i = 0; i + 1 < r.reference.size(); ++i)
        {
            const Vec2 a = r.reference[i], b = r.reference[i + 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const double heading = std::atan2(b.y - a.y, b.x - a.x);
            const auto n = static_cast<int>(std::ceil(len / step));
            for (int k = 0; k <= n; ++k)
            {
                const double t = static_cast<double>(k) / n;
                const Pose p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), heading};
                if (!map.isValid(r.footprint(p)))
                {
                    std::ostringstream where;
                    where << "(" << p.x << ", " << p.y << ")";
                    return where.str();
                }
            }
        }
        return "";
    }
} // namespace

TEST_CASE("built-in suite: names, order and descriptions", "[scenario]")
{
    const auto infos = builtinScenarios();
    REQUIRE(infos.size() >= 14);
    for (int k = 1; k <= 9; ++k)
        CHECK(infos[k - 1].name == "paper-" + std::to_string(k));
    for (const auto &info : infos)
    {
        CHECK_FALSE(info.description.empty());
        CHECK(std::filesystem::path(info.path).stem() == info.name);
    }
    CHECK(builtinScenarioNames().size() == infos.size());
}

TEST_CASE("built-in suite: every scenario loads with valid poses and free references", "[scenario]")
{
    std::size_t largest = 0;
    for (const auto &name : builtinScenarioNames())
    {
        INFO("scenario " << name);
        const Scenario s = resolveScenario(name, referencePlanner());
        CHECK(s.name == name);
        largest = std::max(largest, s.robots.size());
        const ObstacleMap map(s.map);
        for (const RobotSpec &r : s.robots)
        {
            INFO("robot " << r.id);
            REQUIRE(r.reference.size() >= 2);
            CHECK(r.reference.front().x == r.start.x);
            CHECK(r.reference.front().y == r.start.y);
            CHECK(r.reference.back().x == r.goal.x);
            CHECK(r.reference.back().y == r.goal.y);
            CHECK(firstInvalidReferencePose(map, r) == "");
        }
    }
    CHECK(largest >= 20);
}

TEST_CASE("built-in suite: paper-k has k+1 robots of 3.2 x 0.8", "[scenario]")
{
    for (int k = 1; k <= 9; ++k)
    {
        const Scenario s = resolveScenario("paper-" + std::to_string(k));
        CHECK(s.robots.size() == static_cast<std::size_t>(k + 1));
        for (const RobotSpec &r : s.robots)
        {
            CHECK(r.length == 3.2);
            CHECK(r.width == 0.8);
        }
    }
}
