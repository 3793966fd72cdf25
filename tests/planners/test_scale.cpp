// 100 robots within a test's reach: grid-3x3-100 (docs/scenarios.md) evaluated at a tiny dRRT*
// budget, with every part of an evaluation run (lattices, search, grading), and planned by PP.

#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/Validator.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::problems;

TEST_CASE("100 robots: an evaluation of grid-3x3-100 at a tiny budget runs the whole pipeline", "[scale]")
{
    Registry<Problem> registry("problem");
    registerPlanningProblems(registry);
    const auto problem = registry.create("lattice:scenario=grid-3x3-100,iterations=40");
    REQUIRE(problem->bounds().dimension() == 200);
    const std::vector<double> x(200, 3.0);
    const Evaluation e = problem->evaluate(x);
    CHECK(e.metrics.at("connected") == 1.0);
    CHECK(e.metrics.at("iterations") == 40.0);
    CHECK(e.metrics.at("lattice_vertices") > 100.0);
    CHECK(e.metrics.at("narrow_checks") > 0.0); // robots met: the broad phase let some pairs through
    CHECK(std::isfinite(e.cost));
    // Graded: infeasible at this budget, so by the robots' progress, above every feasible cost.
    if (!e.feasible)
        CHECK(e.metrics.at("robots_at_goal") < 100.0);
}

TEST_CASE("100 robots: PP plans grid-3x3-100 and the validator accepts every trajectory", "[scale]")
{
    // About 2 s with PP's broad phase (14 s before it).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const planners::CentralizedProblem problem(planners::resolveScenario("grid-3x3-100", planners::referencePlanner()));
    const planners::Scenario &s = problem.scenario();
    REQUIRE(s.robots.size() == 100);
    auto pp = std::make_shared<planners::PrioritizedPlanner>(
        problem.spaceInformation(), s,
        planners::buildLattices(s, *problem.map(), planners::defaultLatticeBase, planners::defaultLatticeHeight, 0.1));
    const auto pdef = problem.setup().getProblemDefinition();
    pdef->clearSolutionPaths();
    pp->setProblemDefinition(pdef);
    pp->setup();
    const ompl::base::PlannerStatus status = pp->solve(ompl::base::timedPlannerTerminationCondition(60.0));
    INFO(pp->failure());
    REQUIRE(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    const planners::ValidationReport report = planners::validateTrajectories(s, pp->trajectories());
    INFO(report.reason);
    CHECK(report.valid);
    CHECK(report.makespan > 0.0);
}
