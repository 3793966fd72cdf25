#include "junction/planners/lattice/DefaultLattices.h"

#include "junction/planners/scenario/PlanningError.h"

#include <stdexcept>

namespace junction::planners
{
    Lattices buildLattices(const Scenario &scenario, const ObstacleMap &map, double base, double height, double maxStep)
    {
        Lattices lattices;
        for (const RobotSpec &robot : scenario.robots)
        {
            if (robot.reference.size() < 2)
                throw PlanningError("scenario " + scenario.name + ": robot " + robot.id +
                                    " has no reference path to build its lattice on");
            lattices.push_back(std::make_shared<const LatticeRoadmap>(robot, ReferencePath(robot.reference), base,
                                                                      height, map, maxStep));
        }
        return lattices;
    }
} // namespace junction::planners
