#pragma once
// The lattice roadmaps that dRRT* and prioritized planning use when no optimizer chooses x: one
// (b, h) for every robot, by default the centre of the paper's search box b in [1, 6], h in [0.5, 5].

#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"

#include <memory>
#include <vector>

namespace junction::planners
{
    constexpr double defaultLatticeBase = 3.5;
    constexpr double defaultLatticeHeight = 2.75;

    /** G_i of every robot around its reference path with base b and height h; edges are checked on
        the map with resolution maxStep. Throws PlanningError naming the robot when it has
        no reference path. */
    std::vector<std::unique_ptr<LatticeRoadmap>> buildLattices(const Scenario &scenario, const ObstacleMap &map,
                                                               double base, double height, double maxStep);

    /** Plain pointers to the roadmaps, in robot order (what DrrtStar takes). */
    std::vector<const LatticeRoadmap *> latticePointers(const std::vector<std::unique_ptr<LatticeRoadmap>> &lattices);
} // namespace junction::planners
