#pragma once
// Pictures of a solution, after the paper's figures: the trajectories in robot colours (Fig. 7) and
// snapshots over time (Fig. 8). The lattice picture (Fig. 6) is in lattice/LatticePicture.h.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <string>
#include <vector>

namespace junction::planners
{
    /** Map and every robot's trajectory as a line in its colour, with start and goal footprints. */
    std::string trajectoryPicture(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                  const std::string &title, double pixels = 700.0);

    /** `count` panels (>= 2) at equally spaced times from 0 to the makespan, `columns` a row: the
        robots' footprints at that instant over the paths driven so far. */
    std::string snapshotPicture(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                std::size_t count = 8, std::size_t columns = 4, double panelPixels = 300.0);
} // namespace junction::planners
