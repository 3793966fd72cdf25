#pragma once
// The final runs of timed trajectories driven at full speed (docs/planning.md, "Final runs"): a plan
// whose timings were rounded up to a time step (prioritized planning's) keeps its paths and waits,
// and its robots arrive as early as their paths allow from their last waits. Only what the
// validator accepts is kept.

#include "junction/planners/scenario/Objective.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Validator.h"

#include <cstddef>
#include <vector>

namespace junction::planners
{
    /** Validated trajectories (`report` is their validation) with final runs at full speed
        (finalRunAtFullSpeed, Trajectory.h) where the validator accepts them and `objective`
        (baseline `freeFlow`) strictly gains: every robot's at once, else one robot at a time, the
        latest to arrive first (ties by index). Returns how many robots were sped up; `trajectories`
        and `report` then describe the new plan. Deterministic; at most one validation more than the
        number of robots whose final run can gain. */
    std::size_t tightenFinalRuns(const Scenario &scenario, const Objective &objective, double freeFlow,
                                 std::vector<RobotTrajectory> &trajectories, ValidationReport &report);
} // namespace junction::planners
