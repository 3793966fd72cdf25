#include "PlanningFixtures.h"
#include "junction/framework/Rng.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/DrrtStar.h"
#include "junction/planners/StateSpaces.h"
#include "junction/planners/lattice/DefaultLattices.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Validator.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

using namespace junction;
using namespace junction::planners;
using namespace junction::problems;
using namespace junction::test;

namespace
{
    /** A robot doing one motion over t in [0, 1], as a trajectory the validator can check. */
    RobotTrajectory asTrajectory(const std::string &id, const FootprintMotion &m)
    {
        RobotTrajectory t;
        t.id = id;
        t.maxSpeed = 100.0;
        t.waypoints = {{0.0, m.from}, {1.0, m.to}};
        return t;
    }

    FootprintMotion randomMotion(Rng &rng)
    {
        const Pose from{rng.uniform(10.0, 16.0), rng.uniform(10.0, 16.0), rng.uniform(-3.14, 3.14)};
        if (rng.uniform() < 0.2)
            return {from, from, 3.2, 0.8};
        const double len = rng.uniform(0.5, 5.0);
        const double dir = rng.uniform(-3.14, 3.14);
        const Pose to{from.x + len * std::cos(dir), from.y + len * std::sin(dir),
                      normalizeAngle(from.theta + rng.uniform(-1.2, 1.2))};
        return {from, to, 3.2, 0.8};
    }

    /** The lattices (base 3, height 1.5) of a scenario's robots. */
    Lattices latticesOf(const Scenario &s)
    {
        const ObstacleMap map(s.map);
        Lattices lattices;
        for (const auto &r : s.robots)
            lattices.push_back(
                std::make_shared<const LatticeRoadmap>(r, ReferencePath(r.reference), 3.0, 1.5, map, 0.1));
        return lattices;
    }

    /** The scenario's starts and goals as the planner's problem. */
    void setEnds(ompl::base::Planner &planner, const Scenario &s, const ompl::base::SpaceInformationPtr &si)
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goal(si);
        for (unsigned i = 0; i < s.robots.size(); ++i)
        {
            setRobotPose(start.get(), i, s.robots[i].start);
            setRobotPose(goal.get(), i, s.robots[i].goal);
        }
        pdef->setStartAndGoalStates(start, goal);
        planner.setProblemDefinition(pdef);
    }
} // namespace

TEST_CASE("composite conflicts never miss a collision the validator finds", "[drrt]")
{
    Scenario s; // the map plays no part: motions stay well inside it
    s.map.width = 30.0;
    s.map.height = 30.0;
    s.robots.resize(2);
    s.robots[0].id = "a";
    s.robots[1].id = "b";
    s.robots[0].maxSpeed = s.robots[1].maxSpeed = 100.0;
    Rng rng(7);
    int collisions = 0, free = 0, conservativeOnly = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        const FootprintMotion a = randomMotion(rng);
        const FootprintMotion b = randomMotion(rng);
        s.robots[0].start = a.from;
        s.robots[0].goal = a.to;
        s.robots[1].start = b.from;
        s.robots[1].goal = b.to;
        ValidationReport report = validateTrajectories(s, {asTrajectory("a", a), asTrajectory("b", b)});
        const bool collide = !report.valid;
        INFO("trial " << trial << ": " << report.reason);
        if (collide)
            REQUIRE(report.reason.find("overlap") != std::string::npos);
        CompositeConflicts conflicts({{halfDiagonal(3.2, 0.8), {a}}, {halfDiagonal(3.2, 0.8), {b}}}, 0.1);
        const bool flagged = conflicts.conflict(0, 0, 1, 0);
        if (collide)
            REQUIRE(flagged);
        collisions += collide ? 1 : 0;
        free += collide ? 0 : 1;
        conservativeOnly += flagged && !collide ? 1 : 0;
        // The cache answers the same, in either robot order.
        CHECK(conflicts.conflict(1, 0, 0, 0) == flagged);
    }
    // Both outcomes occur, and conservatism costs little.
    CHECK(collisions > 300);
    CHECK(free > 300);
    CHECK(conservativeOnly < collisions / 10);
}

TEST_CASE("dRRT* solves a four-way crossing, the validator accepts the trajectories", "[drrt]")
{
    for (std::size_t n : {1, 2, 4})
    {
        const Scenario s = crossScenario(n);
        const LatticePipeline planner(s, {});
        std::vector<double> x;
        for (std::size_t i = 0; i < n; ++i)
        {
            x.push_back(3.0);
            x.push_back(1.5);
        }
        const LatticePlan plan = planner.plan(x, 1);
        INFO(n << " robots: " << plan.validation.reason);
        REQUIRE(plan.solved);
        CHECK(plan.validation.valid);
        CHECK(plan.cost >= plan.lowerBound - 1e-9);
        CHECK(plan.cost == Approx(plan.validation.totalLength));
        CHECK(plan.trajectories.size() == n);
        for (const auto &t : plan.trajectories)
        {
            CHECK(t.waypoints.front().pose.x == Approx(s.robots[&t - &plan.trajectories[0]].start.x));
            CHECK(t.waypoints.back().pose.x == Approx(s.robots[&t - &plan.trajectories[0]].goal.x));
        }
        if (n == 1)
            CHECK(plan.cost == Approx(56.0)); // alone, the robot follows its q chain
    }
}

TEST_CASE("dRRT*: same seed and x give the same path, the seed changes the search", "[drrt]")
{
    const Scenario s = crossScenario(4);
    const LatticePipeline planner(s, {});
    const std::vector<double> x{2.5, 1.0, 3.5, 2.0, 2.0, 1.5, 4.0, 0.8};
    const LatticePlan a = planner.plan(x, 11);
    const LatticePlan b = planner.plan(x, 11);
    REQUIRE(a.solved == b.solved);
    CHECK(a.cost == b.cost);
    CHECK(a.iterations == b.iterations);
    CHECK(a.treeSize == b.treeSize);
    REQUIRE(a.steps.size() == b.steps.size());
    for (std::size_t k = 0; k < a.steps.size(); ++k)
        for (std::size_t i = 0; i < a.steps[k].size(); ++i)
            CHECK(a.steps[k][i].x == b.steps[k][i].x);
}

TEST_CASE("dRRT* as an OMPL planner: parameters, progress properties, status", "[drrt]")
{
    const Scenario s = crossScenario(2);
    const ObstacleMap map(s.map);
    Lattices lattices;
    for (const auto &r : s.robots)
        lattices.push_back(std::make_shared<const LatticeRoadmap>(r, ReferencePath(r.reference), 3.0, 1.5, map, 0.1));
    auto si = makeCompositeSpaceInformation(s, std::make_shared<ObstacleMap>(s.map), 0.05);
    DrrtStar planner(si, lattices, s.robots);
    CHECK(planner.params().hasParam("iterations"));
    CHECK(planner.params().hasParam("goal_bias"));
    CHECK(planner.params().hasParam("fast_waiting"));
    CHECK(planner.params().hasParam("max_step"));
    CHECK(planner.getPlannerProgressProperties().count("best cost REAL") == 1);
    CHECK(planner.getPlannerProgressProperties().count("iterations INTEGER") == 1);
    CHECK_THROWS(planner.setGoalBias(1.5));

    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    ompl::base::ScopedState<> start(si), goal(si);
    for (unsigned i = 0; i < 2; ++i)
    {
        setRobotPose(start.get(), i, s.robots[i].start);
        setRobotPose(goal.get(), i, s.robots[i].goal);
    }
    pdef->setStartAndGoalStates(start, goal);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const auto status = planner.solve(ompl::base::plannerNonTerminatingCondition());
    REQUIRE(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK(pdef->hasExactSolution());
    CHECK(planner.bestCost() >= planner.lowerBound() - 1e-9);
    CHECK(planner.getPlannerProgressProperties().at("best cost REAL")() != "inf");
    ompl::base::PlannerData data(si);
    planner.getPlannerData(data);
    CHECK(data.numVertices() == planner.treeSize());

    // A goal that is not the lattice goal is refused (quietly: the planner's error is expected).
    ompl::base::ScopedState<> wrong(goal);
    wrong->as<ompl::base::CompoundState>()->as<ompl::base::SE2StateSpace::StateType>(0)->setX(40.0);
    auto pdef2 = std::make_shared<ompl::base::ProblemDefinition>(si);
    pdef2->setStartAndGoalStates(start, wrong);
    planner.setProblemDefinition(pdef2);
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    CHECK(planner.solve(ompl::base::plannerNonTerminatingCondition()) == ompl::base::PlannerStatus::INVALID_GOAL);
    ompl::msg::setLogLevel(level);
}

TEST_CASE("dRRT* without its OMPL path: the same solution and status, no path in the problem definition", "[drrt]")
{
    const Scenario s = crossScenario(2);
    const Lattices lattices = latticesOf(s);
    auto si = makeCompositeSpaceInformation(s, std::make_shared<ObstacleMap>(s.map), 0.05);
    struct Outcome
    {
        ompl::base::PlannerStatus status;
        bool path;
        std::vector<CompositeVertex> vertices;
        double executed;
    };
    auto solve = [&](bool records)
    {
        DrrtStar planner(si, lattices, s.robots);
        CHECK(planner.getRecordsPath());
        planner.setRecordsPath(records);
        planner.setObjective("delay"); // a retimed plan: the path with the most states
        planner.setSeed(3);
        setEnds(planner, s, si);
        planner.setup();
        const auto status = planner.solve(ompl::base::plannerNonTerminatingCondition());
        return Outcome{status, planner.getProblemDefinition()->hasSolution(), planner.solutionVertices(),
                       planner.executedCost()};
    };
    const Outcome with = solve(true), without = solve(false);
    REQUIRE(with.status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK(with.path);
    CHECK(without.status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK_FALSE(without.path);
    CHECK(without.vertices == with.vertices);
    CHECK(without.executed == with.executed);
}

TEST_CASE("the lattice pipeline plans on the scenario's centralized problem", "[drrt]")
{
    const Scenario s = crossScenario(2);
    LatticePipelineSettings settings;
    settings.maxStep = 0.07;
    const LatticePipeline pipeline(s, settings);
    const CentralizedProblem &problem = pipeline.problem();
    CHECK(problem.scenario().name == s.name);
    CHECK(problem.settings().maxStep == 0.07);
    CHECK(atPoses(problem.start(), startPoses(s)));
    // Each plan gets its own problem definition with the problem's start and goal.
    const auto a = problem.newProblemDefinition(), b = problem.newProblemDefinition();
    CHECK(a != b);
    REQUIRE(a->getStartStateCount() == 1);
    CHECK(atPoses(a->getStartState(0), startPoses(s)));
    CHECK(a->getGoal() == problem.setup().getProblemDefinition()->getGoal());
    CHECK(a->getGoal()->isSatisfied(problem.goal()));
}

TEST_CASE("dRRT*'s knobs are declared once: the planner, the pipeline and the lattice problem take them", "[drrt]")
{
    const ParamSet knobs = DrrtStar::parameters();
    const Scenario s = crossScenario(2);
    const CentralizedProblem problem(s);
    DrrtStar planner(problem.spaceInformation(),
                     buildLattices(s, *problem.map(), defaultLatticeBase, defaultLatticeHeight, 0.1), s.robots);
    CHECK(planner.getIterations() == knobs.integer("iterations"));
    CHECK(planner.getGoalBias() == knobs.real("goal_bias"));
    CHECK(planner.getFastWaiting() == knobs.boolean("fast_waiting"));
    CHECK(planner.getMaxStep() == knobs.real("max_step"));
    CHECK(knobs.real("max_step") == defaultMaxStep);
    CHECK(problem.settings().maxStep == defaultMaxStep);

    const ParamSet lattice = LatticeRoadmapProblem::parameters();
    const LatticePipelineSettings pipeline;
    for (const ParamSpec &spec : knobs.specs())
    {
        INFO(spec.name);
        CHECK(planner.params().hasParam(spec.name));
        REQUIRE(lattice.contains(spec.name));
        const auto &declared = lattice.specs();
        const auto it =
            std::find_if(declared.begin(), declared.end(), [&](const ParamSpec &p) { return p.name == spec.name; });
        CHECK(it->lower == spec.lower);
        CHECK(it->upper == spec.upper);
        if (spec.name != "iterations")
            CHECK(it->defaultValue == spec.defaultValue);
    }
    CHECK(lattice.integer("iterations") == pipeline.iterations); // one evaluation's budget
    CHECK(pipeline.goalBias == knobs.real("goal_bias"));
    CHECK(pipeline.fastWaiting == knobs.boolean("fast_waiting"));
    CHECK(pipeline.maxStep == knobs.real("max_step"));
    CHECK_THROWS_AS(planner.setGoalBias(-0.1), PlanningError);
    CHECK_THROWS_AS(planner.setMaxStep(0.0), PlanningError);
    planner.setMaxStep(2.0); // a problem's resolution is taken even outside max_step's range
    CHECK(planner.getMaxStep() == 2.0);
}

TEST_CASE("dRRT*: the tree's memory bound ends the search with what was found, and says so", "[drrt]")
{
    // The bound follows the robots (bytes per node), not the iteration budget.
    CHECK(DrrtStar::maxNodes(100) < DrrtStar::maxNodes(2));
    CHECK(DrrtStar::maxNodes(100) * 2 * (DrrtStar::nodeBytesPerRobot * 100 + DrrtStar::nodeBytesFixed) <=
          DrrtStar::maxTreeBytes);
    CHECK(DrrtStar::maxNodes(100) == 55347); // 1 GiB at about 19 KB a node: the 100-robot tree measured
    const Scenario s = crossScenario(2);
    auto si = makeCompositeSpaceInformation(s, std::make_shared<ObstacleMap>(s.map), 0.05);
    DrrtStar planner(si, latticesOf(s), s.robots);
    planner.setIterations(100000000); // an absurd budget: only the bound ends it
    planner.setNodeBound(5);          // far fewer than a trip across needs (over 13 lattice steps)
    setEnds(planner, s, si);
    planner.setup();
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto status = planner.solve(ompl::base::plannerNonTerminatingCondition());
    ompl::msg::setLogLevel(level);
    CHECK(planner.treeSize() == 5);
    CHECK(planner.iterationsDone() < 100000000);
    CHECK_THAT(planner.failure(), Catch::Contains("the tree reached its memory bound of 5 nodes for 2 robots"));
    CHECK(status == ompl::base::PlannerStatus::TIMEOUT); // as a spent iteration budget without a solution
}
