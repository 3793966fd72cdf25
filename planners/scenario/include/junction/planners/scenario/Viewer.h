#pragma once
// The plan viewer (docs/viewer.md): one self-contained HTML page that animates one or more
// solutions of a scenario side by side on one clock. The page is the template viewer/plan.html
// (embedded at build time) with the plans as JSON; it fetches nothing.

#include "junction/planners/scenario/Solution.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace junction::planners
{
    struct ViewerPlan
    {
        std::string label; // panel title, e.g. "paper-6: rades, seed 1"
        Solution solution;
        /** Optional: per robot the lattice edges [x1, y1, x2, y2], shown on demand; null for none. */
        nlohmann::json lattices = nullptr;
    };

    /** The measures a panel shows, in this order: sum of lengths, makespan, the time measures
        (flowtime, delay, ...) when the solution has them, the clearances (the validator's) and whether
        it is valid. The page lists the solution's metrics below them. */
    nlohmann::ordered_json viewerMeasures(const Solution &solution);

    /** The page for the plans (at least one), titled `title`. */
    std::string viewerPage(const std::vector<ViewerPlan> &plans, const std::string &title);
} // namespace junction::planners
