#pragma once
// A timed plan on the robots' own lattices (prioritized planning's: each robot drives lattice edges
// and waits at lattice vertices) as a path of the composite roadmap, the form dRRT* searches
// (docs/planning.md, "Seeding with prioritized planning").

#include "junction/planners/lattice/CompositeRoadmap.h"
#include "junction/planners/scenario/Trajectory.h"

#include <cstdint>
#include <string>
#include <vector>

namespace junction::planners
{
    /** The composite path of a timed lattice plan, or why there is none. */
    struct TimedPlanPath
    {
        /** Composite vertices (one lattice vertex per robot), start to goal; empty when the
            conversion failed. */
        std::vector<std::vector<std::uint32_t>> vertices;
        std::string failure;
    };

    /** Turns one trajectory per robot, whose waypoints are poses of that robot's lattice vertices
        joined by its edges, into composite steps that move each robot along at most one edge and
        are free under the roadmap's conservative (synchronized) checks. The drives are taken in the
        plan's order of start times: each step leads with the earliest drive that is free on its
        own and takes along every other robot's next drive that overlaps it in the plan's time when
        the step stays free. Fails (with the reason) when a waypoint is off the lattice or when at
        some point no robot's next drive is free. */
    TimedPlanPath timedPlanPath(CompositeRoadmap &roadmap, const Lattices &lattices,
                                const std::vector<RobotTrajectory> &trajectories);
} // namespace junction::planners
