// The reference planner's work and output are bounded whatever the numbers in a scenario (issue 15,
// repros 2 and 3): its settings are range-checked at load, it counts its footprint checks, and on a
// map far larger than the robot's trip it plans around the trip first.
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/ObstacleMap.h"

#include <catch2/catch.hpp>
#include <chrono>

using namespace junction::planners;
using Catch::Contains;

namespace
{
    std::string loadError(const std::string &text)
    {
        try
        {
            parseScenario(text, "bounds.yaml", referencePlanner());
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        return "";
    }

    const std::string oneRobot = "robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0]}]\n";
} // namespace

TEST_CASE("reference bounds: reference_* values outside their ranges are refused at load with file:line:field")
{
    for (const char *setting :
         {"reference_iterations: 1e20", "reference_attempts: 1e20", "reference_seed: 1e300", "reference_seed: -1",
          "reference_spacing: 1e-300", "reference_spacing: 1e-7", "reference_iterations: 2.5",
          "reference_corner_radius: 1e300", "reference_margin: -1", "reference_margin: .nan"})
    {
        const std::string key = std::string(setting).substr(0, std::string(setting).find(':'));
        const std::string error =
            loadError("name: b\nmap: {size: 60}\nplanner: {" + std::string(setting) + "}\n" + oneRobot);
        CHECK_THAT(error,
                   Contains("bounds.yaml:3:") && Contains("field 'planner." + key + "'") && Contains("expected a"));
    }
    // The ranges hold even when the planner section has no robot to plan for.
    CHECK_THAT(loadError("name: b\nmap: {size: 60}\nplanner: {reference_iterations: 1e20}\n"
                         "robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0], reference: [[10, 10], [50, 10]]}]\n"),
               Contains("planner.reference_iterations"));
    // Values in range load.
    CHECK(
        loadError("name: b\nmap: {size: 60}\nplanner: {reference_iterations: 1e7, reference_seed: 9007199254740992}\n" +
                  oneRobot)
            .empty());
}

TEST_CASE("reference bounds: a map larger than 1000 km is refused at load")
{
    CHECK_THAT(loadError("name: b\nmap: {size: 1e12}\n" + oneRobot),
               Contains("bounds.yaml:2:") && Contains("map.size") && Contains("at most"));
}

TEST_CASE("reference bounds: planning on a 100 km map stops at the work bound with a clear reason")
{
    // The repro, with a smaller work bound so that the test takes a second.
    const Scenario s = parseScenario("{name: huge, map: {size: 100000, obstacles: [[[40000,0],[40010,0],"
                                     "[40010,99000],[40000,99000]]]}, robots: [{id: a, start: [10,10,0], "
                                     "goal: [99990,10,0]}]}",
                                     "huge.yaml");
    const ObstacleMap map(s.map);
    ReferencePlannerSettings settings;
    settings.maxSweepSamples = 5000000;
    std::string why;
    const auto start = std::chrono::steady_clock::now();
    CHECK(planReference(map, s.robots[0], 1, settings, &why).empty());
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 20.0);
    CHECK_THAT(why, Contains("gave up for robot 'a' after 5000000 footprint checks"));
}

TEST_CASE("reference bounds: a short trip on a 100 km map is planned around the trip, as on a small map")
{
    const std::string robots = "robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0]}, "
                               "{id: b, start: [10, 30, 0], goal: [50, 30, 0]}]}";
    const Scenario small = parseScenario("{name: far, map: {size: 60}, " + robots, "small.yaml", referencePlanner());
    const auto start = std::chrono::steady_clock::now();
    const Scenario large =
        parseScenario("{name: far, map: {size: 100000}, " + robots, "large.yaml", referencePlanner());
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5.0);
    for (std::size_t i = 0; i < 2; ++i)
    {
        CHECK(large.robots[i].reference.size() >= 2);
        CHECK(large.robots[i].reference.size() == small.robots[i].reference.size());
    }
}

TEST_CASE("reference bounds: a reference of more points than the bound is refused")
{
    const Scenario s = parseScenario("{name: corner, map: {size: 60, obstacles: [[[20, 0], [40, 0], [40, 40], "
                                     "[20, 40]]]}, robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0]}]}",
                                     "corner.yaml");
    const ObstacleMap map(s.map);
    ReferencePlannerSettings settings;
    settings.spacing = 0.01;
    settings.maxPoints = 50;
    std::string why;
    CHECK(planReference(map, s.robots[0], 1, settings, &why).empty());
    CHECK_THAT(why, Contains("more than 50 points") && Contains("reference_spacing"));
}
