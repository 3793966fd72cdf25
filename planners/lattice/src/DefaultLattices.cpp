#include "junction/planners/lattice/DefaultLattices.h"

#include "junction/planners/scenario/PlanningError.h"

#include <stdexcept>

namespace junction::planners
{
    std::vector<std::unique_ptr<LatticeRoadmap>> buildLattices(const Scenario &scenario, const ObstacleMap &map,
                                                               double base, double height, double maxStep)
    {
        std::vector<std::unique_ptr<LatticeRoadmap>> lattices;
        for (const RobotSpec &robot : scenario.robots)
        {
            if (robot.reference.size() < 2)
                throw PlanningError("scenario " + scenario.name + ": robot " + robot.id +
                                    " has no reference path to build its lattice on");
            lattices.push_back(
                std::make_unique<LatticeRoadmap>(robot, ReferencePath(robot.reference), base, height, map, maxStep));
        }
        return lattices;
    }

    std::vector<const LatticeRoadmap *> latticePointers(const std::vector<std::unique_ptr<LatticeRoadmap>> &lattices)
    {
        std::vector<const LatticeRoadmap *> out;
        for (const auto &l : lattices)
            out.push_back(l.get());
        return out;
    }
} // namespace junction::planners
