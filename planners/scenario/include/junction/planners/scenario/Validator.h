#pragma once
// The independent validator: re-checks trajectories from the waypoints alone, against the scenario,
// with exact separating-axis tests and exact distances (Geometry.h) over continuous time. It shares
// nothing with the planner's conservative, cached checks.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <limits>
#include <string>
#include <vector>

namespace junction::planners
{
    struct ValidationSettings
    {
        /** Start and goal poses must match the scenario's within this (position and radians). */
        double poseTolerance = 1e-6;
        /** Smallest time step of the sweep: within it a pair of robots moving at their speed
            bounds could close a gap of at most this many time units times their speeds. */
        double minTimeStep = 1e-6;
        /** Most probes of one check (one robot against one obstacle, the border or another robot over
            one interval of the merged timeline). A motion that stays within minTimeStep's reach of
            contact for longer is reported invalid ("cannot be certified"), so that validation time
            is bounded by the size of the problem, never by the values in it. */
        std::size_t maxStepsPerCheck = 2000000;
        /** Pairs of robots within this distance of each other are measured for min clearance. */
        double clearanceHorizon = 1.0;
        /** Skips the probes that bounds carried between intervals and bounding boxes show could
            neither touch nor change a clearance (validateTrajectories); false probes them all, for
            the tests that show the reports are the same either way. */
        bool skipBoundedProbes = true;
    };

    struct ValidationReport
    {
        bool valid = true;
        /** The first violation found, e.g. "robots r1 and r3 overlap at t=12.500". */
        std::string reason;
        /** Smallest exact gap between two robots over the instants examined; +inf when no two robots
            ever came within clearanceHorizon of touching. */
        double minClearance = std::numeric_limits<double>::infinity();
        /** Smallest exact gap between a robot and an obstacle or the map border. */
        double minMapClearance = std::numeric_limits<double>::infinity();
        double makespan = 0.0;    // latest arrival (a robot arrives at its last waypoint)
        double flowtime = 0.0;    // sum of the robots' arrival times
        double delay = 0.0;       // sum of arrival_i - L(P_i) / v_i: time lost waiting or driving slower
        double totalLength = 0.0; // sum of the path lengths L(P_i)
        std::size_t samples = 0;  // pose pairs examined
    };

    /** Checks that there is one trajectory per scenario robot (matched by id) with the scenario's
        footprint and speed, starting at its start and ending at its goal, never faster than its
        maximum speed, never leaving the map, overlapping an obstacle or another robot at any instant.
        Continuous time is covered by conservative advancement: at each examined instant the exact
        gap d between two shapes is measured, and the next instant is d / (sum of the largest speeds
        of their points) later, so no contact can hide in between; steps never go below
        minTimeStep and the probes of one check never exceed maxStepsPerCheck. A check, or the rest
        of one, whose gaps are bounded below by more than the smallest gap already measured is not
        probed: it can neither touch nor change the clearances reported. So is a probe whose
        shapes' bounding boxes are that far apart, and a check over an interval whose gap at its
        start the intervals before bound that far above its fall (the largest motion of the robot,
        or of the two robots against each other, over the interval). */
    ValidationReport validateTrajectories(const Scenario &scenario, const std::vector<RobotTrajectory> &trajectories,
                                          const ValidationSettings &settings = {});
} // namespace junction::planners
