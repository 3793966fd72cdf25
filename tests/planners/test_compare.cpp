#include "PlanningFixtures.h"
#include "UniformPoints.h"
#include "junction/framework/Spec.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/DrrtStar.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/problems/lattice/OptimizerPlanner.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

using namespace junction;
using namespace junction::planners;
using namespace junction::problems;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using junction::test::UniformPoints;

namespace
{
    /** Solves on a fresh problem definition, stopping at the first exact solution or the time limit. */
    ob::PlannerStatus solveOnce(const CentralizedProblem &problem, const ob::PlannerPtr &planner, double seconds)
    {
        const auto pdef = problem.setup().getProblemDefinition();
        pdef->clearSolutionPaths();
        planner->setProblemDefinition(pdef);
        planner->setup();
        return planner->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(seconds),
                                                                ob::exactSolnPlannerTerminationCondition(pdef)));
    }

    struct QuietOmpl
    {
        QuietOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
} // namespace

namespace
{
    /** Every planner the command line offers, with the optimizer planners over `optimizers`. */
    PlannerRegistry plannerRegistry(const Registry<Optimizer> &optimizers)
    {
        PlannerRegistry registry("planner");
        registerBuiltinPlanners(registry);
        registerOptimizerPlanners(registry, optimizers);
        return registry;
    }
} // namespace

TEST_CASE("the centralized problem: exact start and goal, a per-robot goal region, objective, projection", "[compare]")
{
    QuietOmpl quiet;
    const Scenario s = resolveScenario("paper-1");
    const CentralizedProblem problem(s);
    const auto &si = problem.spaceInformation();
    CHECK(si->isValid(problem.start()));
    CHECK(si->isValid(problem.goal()));
    CHECK(atPoses(problem.start(), startPoses(s)));
    CHECK(atPoses(problem.goal(), goalPoses(s)));

    const auto pdef = problem.setup().getProblemDefinition();
    const auto *goal = dynamic_cast<const RobotwiseGoal *>(pdef->getGoal().get());
    REQUIRE(goal != nullptr);
    CHECK(goal->getThreshold() == Approx(0.2)); // N * tolerance
    ob::ScopedState<> near(si);
    std::vector<Pose> g = goalPoses(s);
    g[0].x -= 0.05;
    g[1].y -= 0.05;
    setCompositePoses(near.get(), g);
    CHECK(goal->isSatisfied(near.get()));
    // One robot too far, although the composite distance is within the threshold.
    g = goalPoses(s);
    g[0].x -= 0.15;
    setCompositePoses(near.get(), g);
    double distance = 0.0;
    CHECK_FALSE(goal->isSatisfied(near.get(), &distance));
    CHECK(distance == Approx(0.15));

    // The projection: the first two robots' positions.
    const auto projection = si->getStateSpace()->getDefaultProjection();
    REQUIRE(projection->getDimension() == 4);
    Eigen::VectorXd p(4);
    projection->project(problem.start(), p);
    CHECK(p[0] == Approx(s.robots[0].start.x));
    CHECK(p[1] == Approx(s.robots[0].start.y));
    CHECK(p[2] == Approx(s.robots[1].start.x));
    CHECK(p[3] == Approx(s.robots[1].start.y));

    // The informed-sampler trap: OMPL's own objective cannot sample a compound of SE(2) spaces, ours can.
    CHECK_THROWS_AS(ob::PathLengthOptimizationObjective(si).allocInformedStateSampler(pdef, 100), ompl::Exception);
    const auto sampler = pdef->getOptimizationObjective()->allocInformedStateSampler(pdef, 100);
    ob::ScopedState<> sample(si);
    CHECK(sampler->sampleUniform(sample.get(), ob::Cost(std::numeric_limits<double>::infinity())));
}

TEST_CASE("composite paths are completed to the exact goals and judged by the independent validator", "[compare]")
{
    QuietOmpl quiet;
    const Scenario s = resolveScenario("paper-1");
    const CentralizedProblem problem(s);
    const auto &si = problem.spaceInformation();
    // r1 drives east while r2 waits below the crossing, then r2 drives north.
    const CompositePoses sequential = {startPoses(s), {s.robots[0].goal, s.robots[1].start}, goalPoses(s)};
    const PathCheck ok = checkCompositePath(problem, compositePath(si, sequential));
    INFO(ok.reason);
    CHECK(ok.validated);
    CHECK_FALSE(ok.completed);
    CHECK(ok.sumLength == Approx(72.0));
    CHECK(ok.makespan == Approx(72.0));
    CHECK(ok.waits == 1);
    REQUIRE(ok.trajectories.size() == 2);

    // Ending in the goal region: completed by a checked motion to the exact goals.
    CompositePoses near = sequential;
    near.back()[1].y -= 0.05;
    const PathCheck completed = checkCompositePath(problem, compositePath(si, near));
    CHECK(completed.validated);
    CHECK(completed.completed);
    CHECK(completed.sumLength == Approx(72.0));

    CompositePoses outside = sequential;
    outside.back()[1].y -= 1.0;
    const PathCheck far = checkCompositePath(problem, compositePath(si, outside));
    CHECK_FALSE(far.validated);
    CHECK(far.reason == "the path does not end in the goal region");

    // Two robots swapping places head-on in one step collide halfway.
    Scenario swap;
    swap.name = "swap";
    swap.map.width = swap.map.height = 40.0;
    swap.robots = {test::straightRobot("a", {10.0, 20.0}, {30.0, 20.0}),
                   test::straightRobot("b", {30.0, 20.0}, {10.0, 20.0})};
    const CentralizedProblem swapProblem(swap);
    const PathCheck crash = checkCompositePath(
        swapProblem, compositePath(swapProblem.spaceInformation(), {startPoses(swap), goalPoses(swap)}));
    CHECK_FALSE(crash.validated);
    CHECK(crash.reason.find("overlap") != std::string::npos);
}

TEST_CASE("planners by name, with parameters through OMPL's ParamSet", "[compare]")
{
    QuietOmpl quiet;
    const CentralizedProblem problem(resolveScenario("paper-1"));
    Registry<Optimizer> optimizers("optimizer");
    optimizers.add<UniformPoints>("uniform", "uniform random points");
    const PlannerContext context{&problem, &optimizers};
    const PlannerRegistry registry = plannerRegistry(optimizers);
    CHECK_FALSE(registry.contains("RADES+dRRT*")); // needs the registered rades (tested through the command line)
    for (const auto *entry : registry.entries())
    {
        const std::string spec = entry->name;
        INFO(spec);
        const ob::PlannerPtr planner = allocatePlanner(registry, spec, context);
        REQUIRE(planner != nullptr);
        CHECK(planner->getSpaceInformation() == problem.spaceInformation());
    }

    const ob::PlannerPtr rrtStar = allocatePlanner(registry, "RRTstar:range=5,goal_bias=0.1", context);
    CHECK(rrtStar->getName() == "RRTstar:range=5,goal_bias=0.1");
    CHECK(std::stod(rrtStar->params()["range"].getValue()) == Approx(5.0));
    CHECK(std::stod(rrtStar->params()["goal_bias"].getValue()) == Approx(0.1));
    CHECK(allocatePlanner(registry, "RRTConnect", context)->getName() == "RRTConnect");
    CHECK(allocatePlanner(registry, "prioritized", context)->getName() == "prioritized");
    CHECK(allocatePlanner(registry, "OptimizerPlanner:optimizer=uniform", context)->getName() ==
          "OptimizerPlanner:optimizer=uniform");
    const ob::PlannerPtr pp = allocatePlanner(registry, "PP:order=longest,base=2", context);
    CHECK(dynamic_cast<PrioritizedPlanner *>(pp.get())->getOrder() == PrioritizedPlanner::Order::LongestFirst);
    const ob::PlannerPtr drrt = allocatePlanner(registry, "dRRT*:iterations=50", context);
    CHECK(dynamic_cast<DrrtStar *>(drrt.get())->getIterations() == 50);

    CHECK_THROWS_WITH(allocatePlanner(registry, "RRTstr", context),
                      Catch::Contains("unknown planner 'RRTstr'") && Catch::Contains("RRTstar"));
    CHECK_THROWS_WITH(allocatePlanner(registry, "RRTstar:rnage=5", context),
                      Catch::Contains("unknown parameter 'rnage'") && Catch::Contains("range"));
    CHECK_THROWS_WITH(allocatePlanner(registry, "PP:order=random", context), Catch::Contains("order"));
    CHECK_THROWS_WITH(allocatePlanner(registry, "dRRT*:base=-1", context),
                      Catch::Contains("base='-1'") && Catch::Contains("a real number in"));
    CHECK_THROWS_WITH(allocatePlanner(registry, "OptimizerPlanner:optimizer=nope", context), Catch::Contains("nope"));

    CHECK(splitSpecList("RRTstar:range=5,goal_bias=0.1, RRTConnect,OptimizerPlanner:optimizer=rades,fes=10") ==
          std::vector<std::string>{"RRTstar:range=5,goal_bias=0.1", "RRTConnect",
                                   "OptimizerPlanner:optimizer=rades,fes=10"});
    CHECK(splitSpecList("dRRT*") == std::vector<std::string>{"dRRT*"});
}

TEST_CASE("OMPL's planners on the composite problem, informed and projection-based ones included, every "
          "exact solution passes the validator",
          "[compare]")
{
    QuietOmpl quiet;
    const Scenario s = resolveScenario("paper-1");
    const CentralizedProblem problem(s);
    const PlannerContext context{&problem, nullptr};
    const Registry<Optimizer> noOptimizers("optimizer");
    const PlannerRegistry registry = plannerRegistry(noOptimizers);
    // Must solve: RRTConnect, and the informed planners that abort on a compound space without our
    // objective. The others must run; when they solve, the validator must agree.
    const std::vector<std::pair<std::string, bool>> planners = {
        {"RRTConnect", true}, {"BITstar", true}, {"InformedRRTstar", true}, {"KPIECE1", false}, {"SBL", false},
        {"ProjEST", false},   {"FMT", false}};
    for (const auto &[name, mustSolve] : planners)
    {
        INFO(name);
        const ob::PlannerPtr planner = allocatePlanner(registry, name, context);
        const ob::PlannerStatus status = solveOnce(problem, planner, mustSolve ? 3.0 : 0.5);
        CHECK(status != ob::PlannerStatus::CRASH);
        CHECK(status != ob::PlannerStatus::ABORT);
        const auto pdef = problem.setup().getProblemDefinition();
        if (mustSolve)
            CHECK(status == ob::PlannerStatus::EXACT_SOLUTION);
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            const PathCheck check = checkCompositePath(problem, *path);
            INFO(check.reason);
            CHECK(check.validated);
            CHECK(check.sumLength >= 72.0 - 1e-9); // both robots' straight lines
        }
    }
}

TEST_CASE("dRRT* on default lattices and the optimizer pipeline run as OMPL planners", "[compare]")
{
    QuietOmpl quiet;
    const Scenario s = resolveScenario("paper-1");
    const CentralizedProblem problem(s);
    Registry<Optimizer> optimizers("optimizer");
    optimizers.add<UniformPoints>("uniform", "uniform random points");
    const PlannerContext context{&problem, &optimizers};
    const PlannerRegistry registry = plannerRegistry(optimizers);
    const auto pdef = problem.setup().getProblemDefinition();

    const ob::PlannerPtr drrt = allocatePlanner(registry, "dRRT*", context);
    REQUIRE(solveOnce(problem, drrt, 5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const PathCheck drrtCheck = checkCompositePath(problem, *pdef->getSolutionPath()->as<og::PathGeometric>());
    CHECK(drrtCheck.validated);
    CHECK(drrtCheck.sumLength == Approx(72.0)); // the straight lines are on the lattices

    const ob::PlannerPtr pipeline =
        allocatePlanner(registry, "OptimizerPlanner:optimizer=uniform,fes=4,iterations=300", context);
    auto *op = dynamic_cast<OptimizerPlanner *>(pipeline.get());
    REQUIRE(op != nullptr);
    CHECK(pipeline->getName() == "OptimizerPlanner:optimizer=uniform,fes=4,iterations=300");
    pdef->clearSolutionPaths();
    pipeline->setProblemDefinition(pdef);
    pipeline->setup();
    REQUIRE(pipeline->solve(ob::timedPlannerTerminationCondition(30.0)) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(op->evaluations() == 4);
    REQUIRE(op->bestX().size() == 4);
    const PathCheck opCheck = checkCompositePath(problem, *pdef->getSolutionPath()->as<og::PathGeometric>());
    CHECK(opCheck.validated);
    CHECK(opCheck.sumLength == Approx(op->bestCost()));

    // The termination condition stops it before the next evaluation.
    pdef->clearSolutionPaths();
    pipeline->clear();
    CHECK(pipeline->solve(ob::PlannerTerminationCondition([] { return true; })) == ob::PlannerStatus::TIMEOUT);
    CHECK(op->evaluations() == 0);
    CHECK_FALSE(pdef->hasSolution());
}
