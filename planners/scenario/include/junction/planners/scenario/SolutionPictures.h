#pragma once
// Pictures of a solution, after the paper's figures: the trajectories in robot colours (Fig. 7) and
// snapshots over time (Fig. 8). The lattice picture (Fig. 6) is in lattice/LatticePicture.h.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <string>
#include <vector>

namespace junction::planners
{
    /** Every robot's trajectory as a line in its colour with a dot every round time step, start and
        goal footprints, ids at the starts, axes in metres and a legend; cropped to the region the
        robots use. */
    std::string trajectoryPicture(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                  const std::string &title, double pixels = 700.0);

    /** `count` panels (>= 2) at equally spaced times from 0 to the makespan, `columns` a row: the
        robots' footprints with their ids at that instant over the paths driven so far and the goals
        outlined, cropped to the region the robots use, with axes. */
    std::string snapshotPicture(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                std::size_t count = 8, std::size_t columns = 3, double panelPixels = 420.0);
} // namespace junction::planners
