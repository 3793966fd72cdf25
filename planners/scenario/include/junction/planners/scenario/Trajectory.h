#pragma once
// Time-parameterized trajectories (docs/file-formats.md, solution.json): waypoints
// [t, x, y, theta]; between two waypoints the robot moves on the segment at constant speed and
// turns linearly along the shorter arc; before the first it stands at the first, after the last at
// the last.

#include "junction/planners/scenario/Geometry.h"
#include "junction/planners/scenario/Scenario.h"

#include <string>
#include <vector>

namespace junction::planners
{
    struct Waypoint
    {
        double t = 0.0;
        Pose pose;
    };

    struct RobotTrajectory
    {
        std::string id;
        double length = 3.2;
        double width = 0.8;
        double maxSpeed = 1.0;
        std::vector<Waypoint> waypoints;

        /** Sum of the Euclidean lengths of the segments. */
        double pathLength() const;
        /** The pose at time t by the contract above (the validator has its own implementation). */
        Pose poseAt(double t) const;
        /** poseAt(t) given `next`, which must be the first waypoint later than t (std::upper_bound
            by time), for callers that walk the waypoints anyway. */
        Pose poseAt(double t, std::vector<Waypoint>::const_iterator next) const;
        /** That `next` for t, walking on from `from` (a waypoint at or before it, as for times that
            never fall): std::upper_bound's answer without its search. */
        std::vector<Waypoint>::const_iterator firstAfter(double t, std::vector<Waypoint>::const_iterator from) const
        {
            while (from != waypoints.end() && from->t <= t)
                ++from;
            return from;
        }
        /** Time of the last waypoint (0 when empty). */
        double arrival() const
        {
            return waypoints.empty() ? 0.0 : waypoints.back().t;
        }
    };

    /** A composite path as poses: steps[k][i] is robot i's pose after k composite steps. */
    using CompositePoses = std::vector<std::vector<Pose>>;

    /** The trajectories of a composite path. Composite step k lasts T_k = max_i len_i / v_i (len_i
        the length of robot i's segment, v_i its maximum speed); within it robot i moves at the
        constant speed len_i / T_k <= v_i, so every robot is at the same fraction of its segment at
        every instant (synchronized interpolation). A waypoint at every step boundary represents the
        motion exactly; the standing still after a robot's last move is dropped (it stands at its
        last waypoint). Throws PlanningError on mismatched sizes. */
    std::vector<RobotTrajectory> buildTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps);

    /** One trajectory per robot with its id, footprint and speed and its first waypoint (t = 0 at
        steps[0]), the start of buildTrajectories and retimeTrajectories; throws PlanningError
        "<what>: ..." on an empty path or a step without one pose per robot. */
    std::vector<RobotTrajectory> startTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                   const std::string &what);

    /** The composite path of timed trajectories: every robot's pose at every waypoint time of any
        robot (between two consecutive times every robot moves linearly, so buildTrajectories of it
        gives the same motion back whenever some robot drives at its maximum speed in every step). */
    CompositePoses compositePoses(const std::vector<RobotTrajectory> &trajectories);

    /** Composite steps in which robot i stood still before its last move. */
    std::size_t waitCount(const RobotTrajectory &trajectory);

    /** The same path and waits with the moves after the last wait (all of them when it never waits)
        driven at the robot's maximum speed; a move already faster than that, or one that only turns,
        keeps its duration. The robot is then ahead of its old timing on that run, so the caller
        validates the plan again (tightenFinalRuns, FinalRuns.h). */
    RobotTrajectory finalRunAtFullSpeed(const RobotTrajectory &trajectory);
} // namespace junction::planners
