#include "junction/planners/CentralizedProblem.h"

#include "junction/planners/MotionValidators.h"
#include "junction/planners/ValidityCheckers.h"
#include "junction/planners/scenario/PlanningError.h"

#include <cmath>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    ob::SpaceInformationPtr makeRobotSpaceInformation(const Scenario &scenario, std::size_t robot,
                                                      std::shared_ptr<const ObstacleMap> map, double maxStep,
                                                      double headingWeight)
    {
        const RobotSpec &r = scenario.robots.at(robot);
        auto si = std::make_shared<ob::SpaceInformation>(makeRobotSpace(scenario.map, "robot-" + r.id, headingWeight));
        const Footprint footprint{r.length, r.width};
        si->setStateValidityChecker(std::make_shared<MapValidityChecker>(si.get(), map, footprint));
        si->setMotionValidator(std::make_shared<MapMotionValidator>(si.get(), map, footprint, maxStep));
        si->setup();
        return si;
    }

    ob::SpaceInformationPtr makeCompositeSpaceInformation(const Scenario &scenario,
                                                          std::shared_ptr<const ObstacleMap> map, double maxStep,
                                                          double headingWeight)
    {
        auto si = std::make_shared<ob::SpaceInformation>(makeCompositeSpace(scenario, headingWeight));
        si->setStateValidityChecker(std::make_shared<CompositeValidityChecker>(si.get(), map, footprints(scenario)));
        si->setMotionValidator(
            std::make_shared<CompositeMotionValidator>(si.get(), map, footprints(scenario), maxStep));
        si->setup();
        return si;
    }

    RobotwiseGoal::RobotwiseGoal(const ob::SpaceInformationPtr &si, const Scenario &scenario, double tolerance)
      : ob::GoalState(si)
      , robots_(scenario.robots.size())
      , tolerance_(tolerance)
    {
        if (!(tolerance >= 0.0))
            throw PlanningError("goal tolerance must be >= 0");
        ob::ScopedState<> goal(si);
        setCompositePoses(goal.get(), goalPoses(scenario));
        setState(goal);
        setThreshold(static_cast<double>(robots_) * tolerance);
    }

    bool RobotwiseGoal::isSatisfied(const ob::State *state) const
    {
        return isSatisfied(state, nullptr);
    }

    bool RobotwiseGoal::isSatisfied(const ob::State *state, double *distance) const
    {
        if (distance != nullptr)
            *distance = distanceGoal(state);
        const auto *space = si_->getStateSpace()->as<ob::CompoundStateSpace>();
        const auto *s = state->as<ob::CompoundState>();
        const auto *g = getState()->as<ob::CompoundState>();
        for (unsigned int i = 0; i < robots_; ++i)
            if (space->getSubspace(i)->distance(s->components[i], g->components[i]) > tolerance_)
                return false;
        return true;
    }

    ob::InformedSamplerPtr
    CompositePathLengthObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr &problem,
                                                            unsigned int maxNumberCalls) const
    {
        return std::make_shared<ob::RejectionInfSampler>(problem, maxNumberCalls);
    }

    RobotsXYProjection::RobotsXYProjection(const ob::StateSpace *space, const MapSpec &map,
                                           std::vector<std::size_t> robots)
      : ob::ProjectionEvaluator(space)
      , robots_(std::move(robots))
      , width_(map.width)
      , height_(map.height)
    {
        if (robots_.empty())
            throw PlanningError("robots' xy projection: no robots");
    }

    unsigned int RobotsXYProjection::getDimension() const
    {
        return static_cast<unsigned int>(2 * robots_.size());
    }

    void RobotsXYProjection::defaultCellSizes()
    {
        cellSizes_.clear();
        for (std::size_t k = 0; k < robots_.size(); ++k)
        {
            cellSizes_.push_back(width_ / 20.0);
            cellSizes_.push_back(height_ / 20.0);
        }
    }

    void RobotsXYProjection::project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
    {
        for (std::size_t k = 0; k < robots_.size(); ++k)
        {
            const Pose p = robotPose(state, robots_[k]);
            projection[static_cast<Eigen::Index>(2 * k)] = p.x;
            projection[static_cast<Eigen::Index>(2 * k + 1)] = p.y;
        }
    }

    CentralizedProblem::CentralizedProblem(Scenario scenario, const CentralizedSettings &settings)
      : scenario_(std::move(scenario))
      , settings_(settings)
      , map_(std::make_shared<ObstacleMap>(scenario_.map))
    {
        if (scenario_.robots.empty())
            throw PlanningError("centralized problem: scenario " + scenario_.name + " has no robots");
        if (!(settings_.maxStep > 0.0))
            throw PlanningError("centralized problem: max_step must be positive");
        const ob::SpaceInformationPtr si = makeCompositeSpaceInformation(scenario_, map_, settings_.maxStep);
        std::vector<std::size_t> projected;
        for (std::size_t i = 0; i < std::min(settings_.projectionRobots, scenario_.robots.size()); ++i)
            projected.push_back(i);
        if (projected.empty())
            projected.push_back(0);
        const ob::StateSpacePtr &space = si->getStateSpace();
        space->registerDefaultProjection(std::make_shared<RobotsXYProjection>(space.get(), scenario_.map, projected));

        setup_ = std::make_shared<og::SimpleSetup>(si);
        start_ = std::make_shared<ob::ScopedState<>>(si);
        goal_ = std::make_shared<ob::ScopedState<>>(si);
        setCompositePoses(start_->get(), startPoses(scenario_));
        setCompositePoses(goal_->get(), goalPoses(scenario_));
        auto pdef = setup_->getProblemDefinition();
        pdef->clearStartStates();
        pdef->addStartState(*start_);
        pdef->setGoal(std::make_shared<RobotwiseGoal>(si, scenario_, settings_.goalTolerance));
        setup_->setOptimizationObjective(std::make_shared<CompositePathLengthObjective>(si));
        // OMPL 1.5.2's SimpleSetup makes its PathSimplifier only in setup(), which
        // ompl::tools::Benchmark never calls: its simplify step (compare --simplify) then used a null
        // simplifier and crashed. This one shortcuts towards the goal region under the objective.
        setup_->getPathSimplifier() =
            std::make_shared<og::PathSimplifier>(si, pdef->getGoal(), setup_->getOptimizationObjective());
    }

    ob::ProblemDefinitionPtr CentralizedProblem::newProblemDefinition() const
    {
        const ob::ProblemDefinitionPtr &own = setup_->getProblemDefinition();
        auto pdef = std::make_shared<ob::ProblemDefinition>(spaceInformation());
        pdef->addStartState(start());
        pdef->setGoal(own->getGoal());
        pdef->setOptimizationObjective(own->getOptimizationObjective());
        return pdef;
    }

    bool atPoses(const ob::State *composite, const std::vector<Pose> &poses)
    {
        constexpr double tol = 1e-6;
        for (std::size_t i = 0; i < poses.size(); ++i)
        {
            const Pose p = robotPose(composite, i);
            if (std::abs(p.x - poses[i].x) > tol || std::abs(p.y - poses[i].y) > tol ||
                std::abs(angleDifference(p.theta, poses[i].theta)) > tol)
                return false;
        }
        return true;
    }

    std::optional<ob::PlannerStatus> checkScenarioEnds(const ob::Planner &planner, const ob::State *start,
                                                       const std::vector<Pose> &starts, const std::vector<Pose> &goals)
    {
        if (start == nullptr || !atPoses(start, starts))
        {
            OMPL_ERROR("%s: the start state is not the scenario's start", planner.getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        ob::ScopedState<> goal(planner.getSpaceInformation());
        setCompositePoses(goal.get(), goals);
        if (!planner.getProblemDefinition()->getGoal()->isSatisfied(goal.get()))
        {
            OMPL_ERROR("%s: the scenario's goal does not satisfy the problem's goal", planner.getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        return std::nullopt;
    }

    namespace
    {
        void appendCompositePoses(og::PathGeometric &path, const ob::SpaceInformationPtr &si,
                                  const CompositePoses &steps)
        {
            ob::State *state = si->allocState();
            for (const auto &poses : steps)
            {
                setCompositePoses(state, poses);
                path.append(state);
            }
            si->freeState(state);
        }
    } // namespace

    og::PathGeometric compositePath(const ob::SpaceInformationPtr &si, const CompositePoses &steps)
    {
        og::PathGeometric path(si);
        appendCompositePoses(path, si, steps);
        return path;
    }

    std::shared_ptr<og::PathGeometric> sharedCompositePath(const ob::SpaceInformationPtr &si,
                                                           const CompositePoses &steps)
    {
        auto path = std::make_shared<og::PathGeometric>(si);
        appendCompositePoses(*path, si, steps);
        return path;
    }

    PathCheck checkCompositePath(const CentralizedProblem &problem, const og::PathGeometric &path)
    {
        PathCheck check;
        const Scenario &s = problem.scenario();
        const std::size_t n = s.robots.size();
        if (path.getStateCount() == 0)
        {
            check.reason = "empty path";
            return check;
        }
        CompositePoses steps;
        for (std::size_t k = 0; k < path.getStateCount(); ++k)
            steps.push_back(robotPoses(path.getState(k), n));
        const ob::State *last = path.getState(path.getStateCount() - 1);
        if (!atPoses(last, goalPoses(s)))
        {
            if (!problem.setup().getProblemDefinition()->getGoal()->isSatisfied(last))
            {
                check.reason = "the path does not end in the goal region";
                return check;
            }
            if (!problem.spaceInformation()->checkMotion(last, problem.goal()))
            {
                check.reason = "the motion from the goal region to the exact goals is not valid";
                return check;
            }
            steps.push_back(goalPoses(s));
            check.completed = true;
        }
        check.trajectories = buildTrajectories(s.robots, steps);
        const ValidationReport report = validateTrajectories(s, check.trajectories);
        check.validated = report.valid;
        check.reason = report.reason;
        check.sumLength = report.totalLength;
        check.makespan = report.makespan;
        check.flowtime = report.flowtime;
        check.delay = report.delay;
        check.minClearance = report.minClearance;
        for (const RobotTrajectory &t : check.trajectories)
            check.waits += waitCount(t);
        return check;
    }
} // namespace junction::planners
