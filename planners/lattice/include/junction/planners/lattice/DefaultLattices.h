#pragma once
// The lattice roadmaps that dRRT* and prioritized planning use when no optimizer chooses x: one
// (b, h) for every robot, by default the centre of the paper's search box b in [1, 6], h in [0.5, 5].

#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"

namespace junction::planners
{
    constexpr double defaultLatticeBase = 3.5;
    constexpr double defaultLatticeHeight = 2.75;

    /** G_i of every robot around its reference path with base b and height h; edges are checked on
        the map with resolution maxStep. Throws PlanningError naming the robot when it has
        no reference path. */
    Lattices buildLattices(const Scenario &scenario, const ObstacleMap &map, double base, double height,
                           double maxStep);
} // namespace junction::planners
