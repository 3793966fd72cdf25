#include "PlanningFixtures.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/Validator.h"

#include <catch2/catch.hpp>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::planners;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** A one-lane corridor 1.4 wide along y = 30 on a 60 x 60 map: robots cannot pass each other. */
    Scenario corridor(Vec2 aFrom, Vec2 aTo, Vec2 bFrom, Vec2 bTo)
    {
        Scenario s;
        s.name = "corridor";
        s.map.width = s.map.height = 60.0;
        s.map.obstacles = {{{0, 0}, {60, 0}, {60, 29.3}, {0, 29.3}}, {{0, 30.7}, {60, 30.7}, {60, 60}, {0, 60}}};
        s.robots = {test::straightRobot("a", aFrom, aTo), test::straightRobot("b", bFrom, bTo)};
        return s;
    }

    struct Run
    {
        ob::PlannerStatus status;
        std::shared_ptr<PrioritizedPlanner> planner;
    };

    Run plan(const CentralizedProblem &problem, const std::string &order = "scenario")
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        auto planner = std::make_shared<PrioritizedPlanner>(
            problem.spaceInformation(), problem.scenario(),
            buildLattices(problem.scenario(), *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1));
        planner->setOrderName(order);
        const auto pdef = problem.setup().getProblemDefinition();
        pdef->clearSolutionPaths();
        planner->setProblemDefinition(pdef);
        planner->setup();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(20.0));
        return {status, planner};
    }
} // namespace

TEST_CASE("prioritized planning coordinates four robots through a cross, its trajectories and its composite "
          "path pass the validator",
          "[prioritized]")
{
    const Scenario s = test::crossScenario(4);
    const CentralizedProblem problem(s);
    const Run run = plan(problem);
    INFO(run.planner->failure());
    REQUIRE(run.status == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(run.planner->failure().empty());
    CHECK(run.planner->plannedRobots() == 4);
    CHECK(run.planner->priorities() == std::vector<std::size_t>{0, 1, 2, 3});

    // Its own timed trajectories, checked directly.
    const auto &trajectories = run.planner->trajectories();
    const ValidationReport own = validateTrajectories(s, trajectories);
    INFO(own.reason);
    CHECK(own.valid);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        CHECK(trajectories[i].arrival() >= trajectories[i].pathLength() / s.robots[i].maxSpeed - 1e-9);

    // The composite path it hands to OMPL, judged like every planner's.
    const auto pdef = problem.setup().getProblemDefinition();
    const PathCheck check = checkCompositePath(problem, *pdef->getSolutionPath()->as<og::PathGeometric>());
    INFO(check.reason);
    CHECK(check.validated);
    CHECK(check.sumLength == Approx(test::sumLength(trajectories)));

    // Deterministic.
    const Run again = plan(problem);
    REQUIRE(again.status == ob::PlannerStatus::EXACT_SOLUTION);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
    {
        REQUIRE(again.planner->trajectories()[i].waypoints.size() == trajectories[i].waypoints.size());
        for (std::size_t k = 0; k < trajectories[i].waypoints.size(); ++k)
            CHECK(again.planner->trajectories()[i].waypoints[k].t == trajectories[i].waypoints[k].t);
    }
}

TEST_CASE("prioritized planning orders robots by scenario order or longest reference first", "[prioritized]")
{
    const Scenario s = resolveScenario("paper-3");
    const CentralizedProblem problem(s);
    const Run run = plan(problem, "longest");
    const auto &order = run.planner->priorities();
    REQUIRE(order.size() == s.robots.size());
    const auto lattices = buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1);
    for (std::size_t k = 1; k < order.size(); ++k)
        CHECK(lattices[order[k - 1]]->pathLength() >= lattices[order[k]]->pathLength());
    CHECK(run.planner->getOrderName() == "longest");
    CHECK_THROWS_WITH(run.planner->setOrderName("shortest"), Catch::Contains("'scenario' or 'longest'"));
}

TEST_CASE("prioritized planning reports explicitly which robot cannot be planned and why", "[prioritized]")
{
    SECTION("the goal of the first robot is the start of the second")
    {
        const CentralizedProblem problem(corridor({5, 30}, {55, 30}, {55, 30}, {10, 30}));
        const Run run = plan(problem);
        CHECK(run.status == ob::PlannerStatus::ABORT);
        CHECK(run.planner->plannedRobots() == 0);
        CHECK(run.planner->failure() ==
              "robot a (priority 1 of 2): its goal overlaps the start of robot b, which is planned after it");
        CHECK_FALSE(problem.setup().getProblemDefinition()->hasSolution());
    }
    SECTION("the first robot parks in the one lane the second one needs")
    {
        const CentralizedProblem problem(corridor({5, 30}, {45, 30}, {55, 30}, {10, 30}));
        const Run run = plan(problem);
        CHECK(run.status == ob::PlannerStatus::ABORT);
        CHECK(run.planner->plannedRobots() == 1);
        CHECK(run.planner->failure().rfind("robot b (priority 2 of 2): no conflict-free path on its lattice", 0) == 0);
        ob::PlannerData data(problem.spaceInformation());
        run.planner->getPlannerData(data);
        CHECK(data.properties.at("failed robot INTEGER") == "1");
        CHECK(data.properties.at("planned robots INTEGER") == "1");
    }
}

TEST_CASE("every planner of a scenario refuses a start or goal that is not the scenario's", "[prioritized]")
{
    const Scenario s = test::crossScenario(2);
    const CentralizedProblem problem(s);
    auto planner = std::make_shared<PrioritizedPlanner>(
        problem.spaceInformation(), problem.scenario(),
        buildLattices(problem.scenario(), *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1));
    planner->setProblemDefinition(problem.newProblemDefinition());
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // The problem's goal is a region around the goals (RobotwiseGoal): the scenario's goal satisfies it.
    CHECK_FALSE(checkScenarioEnds(*planner, problem.start(), startPoses(s), goalPoses(s)).has_value());
    CHECK(checkScenarioEnds(*planner, nullptr, startPoses(s), goalPoses(s)) == ob::PlannerStatus::INVALID_START);
    std::vector<Pose> moved = startPoses(s);
    moved[1].x += 0.5;
    CHECK(checkScenarioEnds(*planner, problem.start(), moved, goalPoses(s)) == ob::PlannerStatus::INVALID_START);
    moved = goalPoses(s);
    moved[0].y += 5.0;
    CHECK(checkScenarioEnds(*planner, problem.start(), startPoses(s), moved) == ob::PlannerStatus::INVALID_GOAL);

    // A problem whose start is not the scenario's is refused by solve.
    auto pdef = std::make_shared<ob::ProblemDefinition>(problem.spaceInformation());
    ob::ScopedState<> start(problem.spaceInformation());
    moved = startPoses(s);
    moved[0].x += 1.0;
    setCompositePoses(start.get(), moved);
    pdef->addStartState(start);
    pdef->setGoal(problem.setup().getProblemDefinition()->getGoal());
    planner->setProblemDefinition(pdef);
    CHECK(planner->solve(ob::plannerNonTerminatingCondition()) == ob::PlannerStatus::INVALID_START);
    ompl::msg::setLogLevel(level);
}
