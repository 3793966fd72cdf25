#pragma once
// The map with reference paths and the lattice roadmaps of every robot, after the paper's Fig. 6.

#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/Scenario.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace junction::planners
{
    /** Map, dashed references, the lattice G_i of every robot (edges and vertices, robot colours),
        starts filled and goals outlined. */
    std::string latticePicture(const Scenario &scenario, const std::vector<const LatticeRoadmap *> &roadmaps,
                               const std::string &title, double pixels = 700.0);

    /** The viewer's lattice layer (Viewer.h): per robot its edges as [x1, y1, x2, y2]. */
    nlohmann::json latticeEdges(const std::vector<const LatticeRoadmap *> &roadmaps);
} // namespace junction::planners
