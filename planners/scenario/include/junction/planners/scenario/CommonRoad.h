#pragma once
// CommonRoad XML (lanelet networks, formats 2018a and 2020a) -> a Junction scenario: the drivable
// area of one intersection, robots queued on its incoming lanes with goals on outgoing lanes, and
// references along the lane centrelines (docs/scenarios.md "From CommonRoad").

#include "junction/planners/scenario/Scenario.h"

#include <cstdint>
#include <string>
#include <vector>

namespace junction::planners
{
    struct CommonRoadImport
    {
        std::size_t robots = 4;
        std::uint64_t seed = 1;
        /** Movements to draw from: any of "left", "straight", "right"; empty means all three. */
        std::vector<std::string> movements;
        /** Side of the square cells whose union outside every lanelet becomes the obstacles (m). */
        double cell = 1.0;
    };

    /** Converts a CommonRoad file. Throws ScenarioError with "file: element: why" on a bad file
        (no lanelets, no intersection, too few movements for the robots asked for, ...). */
    Scenario importCommonRoad(const std::string &path, const CommonRoadImport &options);

    /** "FILE.xml" or "FILE.xml?robots=6&seed=2&movements=left+straight": the form a scenario
        name-or-path takes for an imported file (resolveScenario reads it). */
    Scenario importCommonRoadSpec(const std::string &spec);
} // namespace junction::planners
