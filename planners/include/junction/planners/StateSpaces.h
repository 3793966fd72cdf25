#pragma once
// OMPL state spaces of a scenario: one SE(2) space per robot (bounds = the map), their compound, and
// poses in and out of their states. The space informations with Junction's checkers installed are
// made in CentralizedProblem.h (the checkers include this header, so this one does not include them).

#include "junction/planners/scenario/Geometry.h"
#include "junction/planners/scenario/Scenario.h"

#include <memory>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <vector>

namespace junction::planners
{
    class ObstacleMap;

    /** OMPL's SE(2) distance is |dxy| + headingWeight * |dtheta|; 0.5 is OMPL's default. */
    constexpr double defaultHeadingWeight = 0.5;

    /** SE(2) space of one robot with bounds [0, W] x [0, H], named after the robot. */
    std::shared_ptr<ompl::base::SE2StateSpace> makeRobotSpace(const MapSpec &map, const std::string &name,
                                                              double headingWeight = defaultHeadingWeight);

    /** Compound of one SE(2) space per robot in scenario order, each with weight 1, built with
        addSubspace and locked (operator+ would flatten the SE(2) parts, see reference/planning.md). */
    std::shared_ptr<ompl::base::CompoundStateSpace> makeCompositeSpace(const Scenario &scenario,
                                                                       double headingWeight = defaultHeadingWeight);

    Pose poseOf(const ompl::base::State *se2State);
    /** Writes the pose; the heading is put in OMPL's SO2 range [-pi, pi), where pi itself is refused. */
    void setPose(ompl::base::State *se2State, const Pose &pose);
    /** Robot i's pose in a state of the composite space. */
    Pose robotPose(const ompl::base::State *composite, std::size_t i);
    void setRobotPose(ompl::base::State *composite, std::size_t i, const Pose &pose);
    std::vector<Pose> robotPoses(const ompl::base::State *composite, std::size_t robotCount);
    /** Every robot of the composite state at its pose, in order. */
    void setCompositePoses(ompl::base::State *composite, const std::vector<Pose> &poses);

    /** The composite state with every robot at its start (or goal). */
    void setCompositeStart(const Scenario &scenario, ompl::base::State *composite);
    void setCompositeGoal(const Scenario &scenario, ompl::base::State *composite);
} // namespace junction::planners
