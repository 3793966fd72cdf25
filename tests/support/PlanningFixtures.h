#pragma once
// Small scenarios built in code for the lattice, dRRT*, validator and problem tests.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <cmath>
#include <numbers>

namespace junction::test
{
    using namespace planners;

    /** Sum of the trajectories' path lengths: the paper's cost of a plan. */
    inline double sumLength(const std::vector<RobotTrajectory> &trajectories)
    {
        double total = 0.0;
        for (const RobotTrajectory &t : trajectories)
            total += t.pathLength();
        return total;
    }

    inline RobotSpec straightRobot(const std::string &id, Vec2 from, Vec2 to)
    {
        RobotSpec r;
        r.id = id;
        const double heading = std::atan2(to.y - from.y, to.x - from.x);
        r.start = {from.x, from.y, heading};
        r.goal = {to.x, to.y, heading};
        r.reference = {from, to};
        return r;
    }

    /** A 60 x 60 four-way cross: roads 12 wide along x = 30 and y = 30, four square blocks. */
    inline MapSpec crossMap()
    {
        MapSpec map;
        map.width = 60.0;
        map.height = 60.0;
        map.obstacles = {{{0, 0}, {24, 0}, {24, 24}, {0, 24}},
                         {{36, 0}, {60, 0}, {60, 24}, {36, 24}},
                         {{36, 36}, {60, 36}, {60, 60}, {36, 60}},
                         {{0, 36}, {24, 36}, {24, 60}, {0, 60}}};
        return map;
    }

    /** Robots crossing the centre from the west, south, east and north (first n of them). */
    inline Scenario crossScenario(std::size_t n)
    {
        Scenario s;
        s.name = "test-cross-" + std::to_string(n);
        s.map = crossMap();
        const RobotSpec all[] = {
            straightRobot("east", {2.0, 27.0}, {58.0, 27.0}), straightRobot("north", {33.0, 2.0}, {33.0, 58.0}),
            straightRobot("west", {58.0, 33.0}, {2.0, 33.0}), straightRobot("south", {27.0, 58.0}, {27.0, 2.0})};
        for (std::size_t i = 0; i < n; ++i)
            s.robots.push_back(all[i]);
        return s;
    }

    /** An empty 60 x 60 map with one robot going straight along y = 30. */
    inline Scenario straightScenario()
    {
        Scenario s;
        s.name = "test-straight";
        s.map.width = 60.0;
        s.map.height = 60.0;
        s.robots.push_back(straightRobot("r1", {2.0, 30.0}, {58.0, 30.0}));
        return s;
    }
} // namespace junction::test
