// dRRT* seeded with prioritized planning on the same lattices (seed=pp): the conversion of PP's plan
// into a composite path, the never-worse guarantee per objective, and the parameter's checks.

#include "PlanningFixtures.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/DrrtStar.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/lattice/CompositeRoadmap.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/lattice/TimedPlanPath.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Retiming.h"
#include "junction/planners/scenario/Validator.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::planners;
using namespace junction::problems;
namespace ob = ompl::base;

namespace
{
    /** PP alone on the given lattices, as the seed runs it (its defaults, the problem's resolution). */
    std::vector<RobotTrajectory> prioritized(const CentralizedProblem &problem, const Lattices &lattices)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        PrioritizedPlanner pp(problem.spaceInformation(), problem.scenario(), lattices);
        pp.setMaxStep(problem.settings().maxStep);
        const auto pdef = problem.newProblemDefinition();
        pp.setProblemDefinition(pdef);
        pp.setup();
        REQUIRE(pp.solve(ob::plannerNonTerminatingCondition()) == ob::PlannerStatus::EXACT_SOLUTION);
        return pp.trajectories();
    }

    CompositePoses posesOf(const Lattices &lattices, const std::vector<std::vector<std::uint32_t>> &vertices)
    {
        CompositePoses steps;
        for (const auto &v : vertices)
        {
            std::vector<Pose> poses;
            for (std::size_t i = 0; i < v.size(); ++i)
                poses.push_back(lattices[i]->vertex(v[i]).pose);
            steps.push_back(std::move(poses));
        }
        return steps;
    }
} // namespace

TEST_CASE("a PP plan becomes a composite path of free steps that the validator accepts", "[drrt][seed]")
{
    const Scenario s = test::crossScenario(4);
    const CentralizedProblem problem(s);
    const Lattices lattices = buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1);
    const std::vector<RobotTrajectory> plan = prioritized(problem, lattices);
    CompositeRoadmap roadmap(lattices, s.robots, 0.1);

    const TimedPlanPath path = timedPlanPath(roadmap, lattices, plan);
    INFO(path.failure);
    REQUIRE(path.failure.empty());
    REQUIRE(path.vertices.size() >= 2);
    std::vector<std::uint32_t> motions(s.robots.size());
    for (std::size_t i = 0; i < s.robots.size(); ++i)
    {
        CHECK(path.vertices.front()[i] == roadmap.graph(i).start);
        CHECK(path.vertices.back()[i] == roadmap.graph(i).goal);
    }
    for (std::size_t k = 1; k < path.vertices.size(); ++k)
    {
        REQUIRE(roadmap.adjacent(path.vertices[k - 1].data(), path.vertices[k].data()));
        REQUIRE(roadmap.stepCost(path.vertices[k - 1].data(), path.vertices[k].data(), motions) >= 0.0);
        CHECK(roadmap.stepFree(motions));
    }
    // Robots move together where PP had them move at once: fewer steps than drives.
    std::size_t drives = 0;
    for (const RobotTrajectory &t : plan)
        for (std::size_t k = 1; k < t.waypoints.size(); ++k)
            drives +=
                t.waypoints[k].pose.x != t.waypoints[k - 1].pose.x || t.waypoints[k].pose.y != t.waypoints[k - 1].pose.y
                    ? 1
                    : 0;
    CHECK(path.vertices.size() - 1 < drives);

    // The same edges as PP's plan, executed synchronized and retimed: both valid.
    const CompositePoses steps = posesOf(lattices, path.vertices);
    for (const auto &execution :
         {buildTrajectories(s.robots, steps), retimeTrajectories(s.robots, steps, problem.settings().maxStep)})
    {
        const ValidationReport report = validateTrajectories(s, execution);
        INFO(report.reason);
        CHECK(report.valid);
        CHECK(report.totalLength == Approx(test::sumLength(plan)));
    }

    // A plan that leaves the lattice is refused with the robot and the time.
    std::vector<RobotTrajectory> off = plan;
    off[2].waypoints[1].pose.x += 0.25;
    const TimedPlanPath refused = timedPlanPath(roadmap, lattices, off);
    CHECK(refused.vertices.empty());
    CHECK_THAT(refused.failure, Catch::Contains("robot " + off[2].id + " leaves its lattice"));
}

TEST_CASE("dRRT* with seed=pp is never worse than PP on the same lattices, for every objective", "[drrt][seed]")
{
    const Scenario s = test::crossScenario(4);
    const std::vector<double> x{2.5, 1.0, 3.5, 2.0, 2.0, 1.5, 4.0, 0.8};
    for (const std::string &name : Objective::names())
    {
        INFO(name);
        LatticePipelineSettings settings;
        settings.objective = Objective::parse(name, 0.5);
        settings.seed = "pp";
        settings.iterations = 300;
        const LatticePipeline pipeline(s, settings);
        const LatticePlan plan = pipeline.plan(x, 7);
        REQUIRE(plan.seed.ran);
        REQUIRE(plan.seed.solved);
        CHECK(plan.seed.converted);
        INFO(plan.validation.reason);
        REQUIRE(plan.solved);

        const std::vector<RobotTrajectory> pp = prioritized(pipeline.problem(), plan.roadmaps);
        const ValidationReport ppReport = validateTrajectories(s, pp);
        REQUIRE(ppReport.valid);
        const double ppCost = settings.objective.value(ppReport, plan.freeFlow);
        CHECK(plan.seed.cost == Approx(ppCost));
        CHECK(plan.cost <= ppCost + 1e-9);
        if (plan.seedPlanWon)
            CHECK(plan.cost == Approx(ppCost));
        // Deterministic by (seed, x).
        CHECK(pipeline.plan(x, 7).cost == plan.cost);
    }
}

TEST_CASE("seed is declared once with auto as the default, unknown seeds are refused", "[drrt][seed]")
{
    const ParamSet knobs = DrrtStar::parameters();
    CHECK(knobs.choice("seed") == "auto");
    ParamSet p = LatticeRoadmapProblem::parameters();
    CHECK(p.choice("seed") == "auto");
    CHECK(LatticePipelineSettings::fromParams(p).seed == "auto");
    CHECK_THROWS_WITH(p.set("seed", "cbs"), Catch::Contains("seed") && Catch::Contains("auto") &&
                                                Catch::Contains("none") && Catch::Contains("pp"));
    p.set("seed", "pp");
    CHECK(LatticePipelineSettings::fromParams(p).seed == "pp");

    const Scenario s = test::crossScenario(2);
    const CentralizedProblem problem(s);
    DrrtStar planner(problem.spaceInformation(),
                     buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1), s.robots);
    // auto seeds the time objectives only: length keeps the paper's search.
    CHECK(planner.getSeedPlanner() == "auto");
    CHECK_FALSE(planner.seedsWithPrioritized());
    for (const std::string &name : Objective::names())
    {
        planner.setObjective(name);
        CHECK(planner.seedsWithPrioritized() == (name != "length"));
    }
    CHECK(planner.params().hasParam("seed"));
    CHECK(planner.params().setParam("seed", "none"));
    CHECK_FALSE(planner.seedsWithPrioritized());
    CHECK(planner.params().setParam("seed", "pp"));
    CHECK(planner.getSeedPlanner() == "pp");
    planner.setObjective("length");
    CHECK(planner.seedsWithPrioritized());
    CHECK_THROWS_WITH(planner.setSeedPlanner("cbs"), Catch::Contains("auto|none|pp"));

    Registry<Problem> registry("problem");
    registerPlanningProblems(registry);
    CHECK_THROWS_AS(registry.create("lattice:scenario=paper-1,seed=cbs"), ParamError);
}

TEST_CASE("a seed already at the lower bound ends the search before its first iteration", "[drrt][seed]")
{
    // paper-1: two robots whose shortest paths never meet, so PP's plan is at the bound of length and
    // of delay (each robot at free flow). Before the test also came before the loop, the search ran
    // its whole budget: no node improves on the seed, and the test came only after an added node.
    const Scenario s = resolveScenario("paper-1");
    const std::vector<double> x{3.0, 1.5, 3.0, 1.5};
    for (const std::string &name : {std::string("length"), std::string("delay")})
    {
        INFO(name);
        LatticePipelineSettings settings;
        settings.objective = Objective::parse(name, 0.0);
        settings.seed = "pp";
        const LatticePipeline pipeline(s, settings);
        const LatticePlan seeded = pipeline.plan(x, 1);
        REQUIRE(seeded.solved);
        REQUIRE(seeded.seed.converted);
        CHECK(seeded.iterations == 0);
        CHECK(seeded.cost <= seeded.lowerBound + 1e-9);
        // The unseeded search reaches the same bound on its own, after some iterations.
        settings.seed = "none";
        const LatticePlan unseeded = LatticePipeline(s, settings).plan(x, 1);
        REQUIRE(unseeded.solved);
        CHECK(unseeded.iterations > 0);
        CHECK(seeded.lowerBound == unseeded.lowerBound);
        if (name == "length")
            CHECK(seeded.cost == Approx(unseeded.cost));
    }
}
