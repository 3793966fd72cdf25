#pragma once
// A scenario written back as JSON with every default filled in (the "scenario" of solution.json).
// Needs nlohmann_json on the include path of the code that includes this header.

#include "junction/planners/scenario/Scenario.h"

#include <nlohmann/json.hpp>

namespace junction::planners
{
    /** name, description, map {size: [W, H], obstacles (counter-clockwise)}, robots (id, length,
        width, max_speed, start, goal, reference, and reference_computed when the loader planned it)
        and planner (numbers and booleans as such, other values as strings). Loading the text of
        this JSON gives the same scenario back. */
    nlohmann::json scenarioToJson(const Scenario &scenario);
} // namespace junction::planners
