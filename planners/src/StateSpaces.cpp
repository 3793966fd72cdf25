#include "junction/planners/StateSpaces.h"

#include "junction/planners/scenario/ObstacleMap.h"

#include <numbers>

namespace junction::planners
{
    namespace ob = ompl::base;

    std::shared_ptr<ob::SE2StateSpace> makeRobotSpace(const MapSpec &map, const std::string &name, double headingWeight)
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, 0.0);
        bounds.setLow(1, 0.0);
        bounds.setHigh(0, map.width);
        bounds.setHigh(1, map.height);
        space->setBounds(bounds);
        space->setSubspaceWeight(1, headingWeight);
        if (!name.empty())
            space->setName(name);
        return space;
    }

    std::shared_ptr<ob::CompoundStateSpace> makeCompositeSpace(const Scenario &scenario, double headingWeight)
    {
        auto space = std::make_shared<ob::CompoundStateSpace>();
        for (const RobotSpec &r : scenario.robots)
            space->addSubspace(makeRobotSpace(scenario.map, "robot-" + r.id, headingWeight), 1.0);
        space->setName("composite-" + scenario.name);
        space->lock();
        return space;
    }

    Pose poseOf(const ob::State *se2State)
    {
        const auto *s = se2State->as<ob::SE2StateSpace::StateType>();
        return {s->getX(), s->getY(), s->getYaw()};
    }

    void setPose(ob::State *se2State, const Pose &pose)
    {
        auto *s = se2State->as<ob::SE2StateSpace::StateType>();
        s->setXY(pose.x, pose.y);
        const double a = normalizeAngle(pose.theta); // (-pi, pi]
        s->setYaw(a >= std::numbers::pi ? a - 2.0 * std::numbers::pi : a);
    }

    Pose robotPose(const ob::State *composite, std::size_t i)
    {
        return poseOf(composite->as<ob::CompoundState>()->components[i]);
    }

    void setRobotPose(ob::State *composite, std::size_t i, const Pose &pose)
    {
        setPose(composite->as<ob::CompoundState>()->components[i], pose);
    }

    void setCompositePoses(ob::State *composite, const std::vector<Pose> &poses)
    {
        for (std::size_t i = 0; i < poses.size(); ++i)
            setRobotPose(composite, i, poses[i]);
    }

    std::vector<Pose> robotPoses(const ob::State *composite, std::size_t robotCount)
    {
        std::vector<Pose> poses;
        poses.reserve(robotCount);
        for (std::size_t i = 0; i < robotCount; ++i)
            poses.push_back(robotPose(composite, i));
        return poses;
    }

    void setCompositeStart(const Scenario &scenario, ob::State *composite)
    {
        setCompositePoses(composite, startPoses(scenario));
    }

    void setCompositeGoal(const Scenario &scenario, ob::State *composite)
    {
        setCompositePoses(composite, goalPoses(scenario));
    }
} // namespace junction::planners
