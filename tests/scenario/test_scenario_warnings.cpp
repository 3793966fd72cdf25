// Input that loads but is most likely a mistake gets a warning (issue 15, Deliver 5; docs/reliability.md).
#include "junction/planners/scenario/Scenario.h"

#include <catch2/catch.hpp>

using namespace junction::planners;
using Catch::Contains;

TEST_CASE("scenario warnings: a given reference that crosses an obstacle", "[scenario]")
{
    const std::string map = "{name: w, map: {size: 60, obstacles: [[[25, 0], [35, 0], [35, 20], [25, 20]]]}, robots: ";
    const Scenario crossing = parseScenario(map + "[{id: a, start: [10, 30, 0], goal: [50, 30, 0],\n"
                                                  "  reference: [[10, 30], [30, 10], [50, 30]]}]}",
                                            "crossing.yaml");
    REQUIRE(crossing.warnings.size() == 1);
    CHECK_THAT(crossing.warnings[0],
               Contains("crossing.yaml:2:") && Contains("field 'robots[0].reference': robot 'a': the reference crosses "
                                                        "obstacle map.obstacles[0] between points 0 and 1"));
    // Above the obstacle, or 1 m past its corner: nothing to say.
    CHECK(parseScenario(map + "[{id: a, start: [10, 30, 0], goal: [50, 30, 0], reference: [[10, 30], [50, 30]]}]}",
                        "around.yaml")
              .warnings.empty());
    CHECK(parseScenario(map + "[{id: a, start: [10, 30, 0], goal: [50, 30, 0],\n"
                              "  reference: [[10, 30], [30, 21], [50, 30]]}]}",
                        "near.yaml")
              .warnings.empty());
}

TEST_CASE("scenario warnings: a map far larger than the robots' region", "[scenario]")
{
    const std::string robots = "robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0]}]}";
    const Scenario large = parseScenario("{name: far, map: {size: 100000}, " + robots, "far.yaml");
    REQUIRE(large.warnings.size() == 1);
    CHECK_THAT(large.warnings[0], Contains("far.yaml: field 'map.size': the map (100000 x 100000) is more than 16 "
                                           "times the robots' region (70 x 30"));
    CHECK(parseScenario("{name: near, map: {size: 60}, " + robots, "near.yaml").warnings.empty());
    for (const std::string &name : builtinScenarioNames())
        CHECK(resolveScenario(name).warnings.empty());
}
