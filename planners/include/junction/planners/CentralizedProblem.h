#pragma once
// A scenario as one centralized OMPL problem on the composite space of all robots, so that OMPL's
// geometric planners and Junction's planners plan the same problem: the composite space, validity
// checker and synchronized motion validator of StateSpaces.h, a goal in which every robot is near
// its goal, a path-length objective that informed planners accept on a compound space, and a
// projection for the planners that need one. Decisions are explained in docs/comparison.md.

#include "junction/planners/StateSpaces.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/ObstacleMap.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"
#include "junction/planners/scenario/Validator.h"

#include <memory>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <optional>
#include <string>
#include <vector>

namespace junction::planners
{
    /** One robot against the map: MapValidityChecker and MapMotionValidator installed (maxStep: the
        resolution of its motion checks, FootprintSweep.h), setup() done. */
    ompl::base::SpaceInformationPtr makeRobotSpaceInformation(const Scenario &scenario, std::size_t robot,
                                                              std::shared_ptr<const ObstacleMap> map, double maxStep,
                                                              double headingWeight = defaultHeadingWeight);

    /** All robots: CompositeValidityChecker and CompositeMotionValidator installed, setup() done. */
    ompl::base::SpaceInformationPtr makeCompositeSpaceInformation(const Scenario &scenario,
                                                                  std::shared_ptr<const ObstacleMap> map,
                                                                  double maxStep,
                                                                  double headingWeight = defaultHeadingWeight);

    /** The composite goal: satisfied when every robot is within `tolerance` of its goal pose in its
        own SE(2) metric (|dxy| + heading weight * |dtheta|). It derives from GoalState, so planners
        that want one goal state (dRRT*, prioritized planning) get the exact composite goal, and goal
        sampling draws exactly that state. The threshold is N * tolerance, which keeps OMPL's goal
        region cost-to-go (distanceGoal - threshold) a lower bound on the remaining path length. */
    class RobotwiseGoal : public ompl::base::GoalState
    {
    public:
        RobotwiseGoal(const ompl::base::SpaceInformationPtr &si, const Scenario &scenario, double tolerance);

        bool isSatisfied(const ompl::base::State *state) const override;
        bool isSatisfied(const ompl::base::State *state, double *distance) const override;

        double tolerance() const
        {
            return tolerance_;
        }

    private:
        std::size_t robots_;
        double tolerance_;
    };

    /** Path length in the composite metric (the sum of the robots' SE(2) distances). OMPL 1.5.2's
        PathLengthOptimizationObjective hands informed planners a PathLengthDirectInfSampler, which
        supports only R^n, SE(2) and SE(3) and makes BIT*, InformedRRT*, SORRT* ... abort on a
        compound space. This objective hands out OMPL's generic rejection sampler instead (uniform
        samples kept when their admissible cost estimate can still beat the incumbent), which is
        correct in every space; the planners keep their informed pruning. */
    class CompositePathLengthObjective : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        using ompl::base::PathLengthOptimizationObjective::PathLengthOptimizationObjective;

        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &problem,
                                                                 unsigned int maxNumberCalls) const override;
    };

    /** The xy positions of a few robots: KPIECE1, SBL, ProjEST ... need a projection and a compound
        space has no default one. Cells default to a twentieth of the map on each axis. */
    class RobotsXYProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        RobotsXYProjection(const ompl::base::StateSpace *space, const MapSpec &map, std::vector<std::size_t> robots);

        unsigned int getDimension() const override;
        void defaultCellSizes() override;
        void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;

    private:
        std::vector<std::size_t> robots_;
        double width_;
        double height_;
    };

    struct CentralizedSettings
    {
        /** Resolution of the conservative motion checks (FootprintSweep.h), the same as dRRT*'s. */
        double maxStep = defaultMaxStep;
        /** Per-robot goal tolerance of RobotwiseGoal; paths are completed to the exact goals. */
        double goalTolerance = 0.1;
        /** Robots in the default projection (the first ones in scenario order). */
        std::size_t projectionRobots = 2;
    };

    /** The OMPL problem of a scenario: composite space information with Junction's checkers,
        start = every robot at its start, RobotwiseGoal, CompositePathLengthObjective, and
        RobotsXYProjection registered as the composite space's default projection. */
    class CentralizedProblem
    {
    public:
        CentralizedProblem(Scenario scenario, const CentralizedSettings &settings = {});

        const Scenario &scenario() const
        {
            return scenario_;
        }
        const CentralizedSettings &settings() const
        {
            return settings_;
        }
        const std::shared_ptr<const ObstacleMap> &map() const
        {
            return map_;
        }
        const ompl::base::SpaceInformationPtr &spaceInformation() const
        {
            return setup_->getSpaceInformation();
        }
        ompl::geometric::SimpleSetup &setup() const
        {
            return *setup_;
        }
        /** The exact composite start and goal states. */
        const ompl::base::State *start() const
        {
            return start_->get();
        }
        const ompl::base::State *goal() const
        {
            return goal_->get();
        }
        /** A new problem definition with the setup's start, goal and objective, for a planner that
            must not share the setup's (LatticePipeline::plan runs concurrently on one problem). */
        ompl::base::ProblemDefinitionPtr newProblemDefinition() const;

    private:
        Scenario scenario_;
        CentralizedSettings settings_;
        std::shared_ptr<const ObstacleMap> map_;
        std::shared_ptr<ompl::geometric::SimpleSetup> setup_;
        ompl::base::ScopedStatePtr start_;
        ompl::base::ScopedStatePtr goal_;
    };

    /** True when every robot of the composite state is at the pose within 1e-6 (position and radians). */
    bool atPoses(const ompl::base::State *composite, const std::vector<Pose> &poses);

    /** The first check of every planner of a scenario (dRRT*, PP, OptimizerPlanner): its start state
        (`start`, the planner's next start, may be null) has every robot at `starts`, and every robot at
        `goals` satisfies the planner's goal. Returns the status to give up with (INVALID_START or
        INVALID_GOAL, logged with the planner's name), or nothing when both hold. */
    std::optional<ompl::base::PlannerStatus> checkScenarioEnds(const ompl::base::Planner &planner,
                                                               const ompl::base::State *start,
                                                               const std::vector<Pose> &starts,
                                                               const std::vector<Pose> &goals);

    /** The composite path through the given poses. */
    ompl::geometric::PathGeometric compositePath(const ompl::base::SpaceInformationPtr &si,
                                                 const CompositePoses &steps);
    /** The same, built in place for ProblemDefinition::addSolutionPath: PathGeometric has no move
        constructor, so make_shared of a returned path copies every state again. */
    std::shared_ptr<ompl::geometric::PathGeometric> sharedCompositePath(const ompl::base::SpaceInformationPtr &si,
                                                                        const CompositePoses &steps);

    /** What the independent validator says about a composite path. */
    struct PathCheck
    {
        /** The path (completed to the exact goals) passed the validator. */
        bool validated = false;
        /** Why not, when not validated. */
        std::string reason;
        /** A final motion from the goal region to the exact goals was appended. */
        bool completed = false;
        double sumLength = 0.0;    // sum over robots of Euclidean path lengths
        double makespan = 0.0;     // latest arrival
        double flowtime = 0.0;     // sum of arrivals
        double delay = 0.0;        // sum of arrival - L(P_i) / v_i (ValidationReport)
        double minClearance = 0.0; // smallest robot-robot gap (+inf: never within the horizon)
        std::size_t waits = 0;     // sum over robots of waitCount
        std::vector<RobotTrajectory> trajectories;
    };

    /** Completes the path to the exact goals when its last state is only in the goal region (the
        appended motion must pass the space's motion validator), turns the composite states into
        per-robot trajectories (buildTrajectories: synchronized steps, docs/planning.md) and validates them
        with validateTrajectories. */
    PathCheck checkCompositePath(const CentralizedProblem &problem, const ompl::geometric::PathGeometric &path);
} // namespace junction::planners
