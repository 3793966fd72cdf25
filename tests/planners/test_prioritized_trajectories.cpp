// PrioritizedPlanner::solveTrajectories, dRRT*'s seed: solve() without the composite path.
#include "PlanningFixtures.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/Validator.h"

#include <catch2/catch.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::planners;
namespace ob = ompl::base;

TEST_CASE("prioritized planning's solveTrajectories plans the same trajectories as solve and adds no path",
          "[prioritized]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Scenario s = test::crossScenario(4);
    const CentralizedProblem problem(s);
    const Lattices lattices = buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1);
    auto run = [&](bool path)
    {
        auto planner = std::make_shared<PrioritizedPlanner>(problem.spaceInformation(), s, lattices);
        const auto pdef = problem.setup().getProblemDefinition();
        pdef->clearSolutionPaths();
        planner->setProblemDefinition(pdef);
        planner->setup();
        const auto ptc = ob::timedPlannerTerminationCondition(20.0);
        const ob::PlannerStatus status = path ? planner->solve(ptc) : planner->solveTrajectories(ptc);
        CHECK(status == ob::PlannerStatus::EXACT_SOLUTION);
        CHECK(pdef->hasSolution() == path);
        return planner->trajectories();
    };
    const std::vector<RobotTrajectory> withPath = run(true), without = run(false);
    REQUIRE(without.size() == withPath.size());
    for (std::size_t i = 0; i < without.size(); ++i)
    {
        REQUIRE(without[i].waypoints.size() == withPath[i].waypoints.size());
        for (std::size_t k = 0; k < without[i].waypoints.size(); ++k)
        {
            CHECK(without[i].waypoints[k].t == withPath[i].waypoints[k].t);
            CHECK(without[i].waypoints[k].pose.x == withPath[i].waypoints[k].pose.x);
            CHECK(without[i].waypoints[k].pose.y == withPath[i].waypoints[k].pose.y);
        }
    }
}

TEST_CASE("prioritized planning with final_runs=full_speed keeps its paths and waits, and no robot arrives later",
          "[prioritized]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Scenario s = resolveScenario("paper-5", referencePlanner());
    const CentralizedProblem problem(s);
    const Lattices lattices = buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1);
    auto run = [&](const std::string &finalRuns)
    {
        auto planner = std::make_shared<PrioritizedPlanner>(problem.spaceInformation(), s, lattices);
        planner->params().setParam("final_runs", finalRuns);
        const auto pdef = problem.setup().getProblemDefinition();
        pdef->clearSolutionPaths();
        planner->setProblemDefinition(pdef);
        planner->setup();
        CHECK(planner->solve(ob::timedPlannerTerminationCondition(20.0)) == ob::PlannerStatus::EXACT_SOLUTION);
        ob::PlannerData data(problem.spaceInformation());
        planner->getPlannerData(data);
        CHECK(data.properties.contains("final runs tightened INTEGER") == (finalRuns == "full_speed"));
        return planner->trajectories();
    };
    const std::vector<RobotTrajectory> planned = run("as_planned"), tightened = run("full_speed");
    REQUIRE(tightened.size() == planned.size());
    double gained = 0.0;
    for (std::size_t i = 0; i < planned.size(); ++i)
    {
        REQUIRE(tightened[i].waypoints.size() == planned[i].waypoints.size());
        for (std::size_t k = 0; k < planned[i].waypoints.size(); ++k)
            CHECK(tightened[i].waypoints[k].pose.x == planned[i].waypoints[k].pose.x);
        CHECK(tightened[i].arrival() <= planned[i].arrival());
        gained += planned[i].arrival() - tightened[i].arrival();
    }
    CHECK(gained > 0.0); // the 0.25 time step rounds paper-5's edges up
    CHECK(validateTrajectories(s, tightened).valid);

    auto planner = std::make_shared<PrioritizedPlanner>(problem.spaceInformation(), s, lattices);
    CHECK_THROWS_WITH(planner->setFinalRuns("fast"), Catch::Contains("as_planned") && Catch::Contains("full_speed"));
}
