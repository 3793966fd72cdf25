#pragma once
// Retiming a composite path (docs/planning.md, "Retimed execution"): keep the order in which the
// plan's robots pass each place, drop the synchronization of the steps, and let every robot drive
// each of its edges at its own maximum speed as early as that order allows (a precedence graph in
// the spirit of MAPF-POST and the action dependency graph of Hönig et al.).

#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <vector>

namespace junction::planners
{
    /** The trajectories of a composite path executed asynchronously. Each robot's life is a sequence
        of items, standing at a pose or driving one step's segment, each covering an interval of the
        path's step indices. Two items of different robots whose sweeps may meet (the circumscribed
        discs along the segments, then the footprints sampled at maxStep and grown as in
        SweepSamples: conservative) are kept in the path's order: the later one starts
        only when the earlier one has ended. Items that overlap in step index and involve a standing
        robot were proven apart by the planner's synchronized checks for any timing; two drives of the
        same step whose discs meet (or that the order ties together) are kept synchronized: same start,
        the duration of the slowest. Every event is as early as these constraints allow, so no robot
        arrives later than in buildTrajectories and each drives its own segments at up to its maximum
        speed. Safe when the composite steps were conflict-free under synchronized interpolation by a
        conservative check; callers still validate. Throws PlanningError on mismatched sizes. */
    std::vector<RobotTrajectory> retimeTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                    double maxStep = defaultMaxStep);
} // namespace junction::planners
