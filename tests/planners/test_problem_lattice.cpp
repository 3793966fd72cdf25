#include "PlanningFixtures.h"
#include "junction/framework/Registry.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <catch2/catch.hpp>
#include <future>

using namespace junction;
using namespace junction::planners;
using namespace junction::problems;
using namespace junction::test;

namespace
{
    Registry<Problem> registry()
    {
        Registry<Problem> r("problem");
        registerPlanningProblems(r);
        return r;
    }

    ParamSet defaults()
    {
        ParamSet p = LatticeRoadmapProblem::parameters();
        p.setOwner("lattice");
        return p;
    }

    std::vector<double> uniformX(std::size_t robots, double b, double h)
    {
        std::vector<double> x;
        for (std::size_t i = 0; i < robots; ++i)
        {
            x.push_back(b);
            x.push_back(h);
        }
        return x;
    }
} // namespace

TEST_CASE("lattice problem: registry, name, the paper's bounds", "[problem]")
{
    const auto problem = registry().create("lattice:scenario=paper-3");
    CHECK(problem->name().find("lattice:scenario=paper-3") == 0);
    REQUIRE(problem->dimension() == 8);
    for (std::size_t i = 0; i < 4; ++i)
    {
        CHECK(problem->bounds().lower[2 * i] == 1.0);
        CHECK(problem->bounds().upper[2 * i] == 6.0);
        CHECK(problem->bounds().lower[2 * i + 1] == 0.5);
        CHECK(problem->bounds().upper[2 * i + 1] == 5.0);
    }
    CHECK(problem->threadSafety() == ThreadSafety::Constant);
    // scenario= takes a name or a path: an unknown one is reported when the scenario is resolved.
    CHECK_THROWS_WITH(registry().create("lattice:scenario=no-such-scenario"),
                      Catch::Contains("'no-such-scenario' is neither a scenario file nor a named scenario"));
    CHECK_THROWS_AS(registry().create("lattice:scenario=paper-1,b_min=6,b_max=2"), ParamError);
    CHECK_THROWS_AS(problem->evaluate(std::vector<double>{3.0, 1.5}), std::invalid_argument);
}

TEST_CASE("lattice problem: deterministic in (run seed, x), feasible costs below every penalty", "[problem]")
{
    LatticeRoadmapProblem problem(crossScenario(4), defaults());
    problem.setRunSeed(7);
    const std::vector<double> x{2.5, 1.0, 3.5, 2.0, 2.0, 1.5, 4.0, 0.8};
    const Evaluation a = problem.evaluate(x);
    const Evaluation b = problem.evaluate(x);
    REQUIRE(a.feasible);
    CHECK(a.cost == b.cost);
    for (const auto &[key, value] : a.metrics)
        if (key != "time")
            CHECK(b.metrics.at(key) == value);
    CHECK(a.cost < problem.penaltyBase());
    CHECK(a.metrics.at("feasible") == 1.0);
    CHECK(a.metrics.at("makespan") > 0.0);
    CHECK(a.metrics.at("min_clearance") > 0.0);
    CHECK(a.metrics.count("waits") == 1);
    CHECK(a.metrics.count("iterations") == 1);
    // The planner seed follows the run seed and every bit of x.
    const std::uint64_t seed = problem.plannerSeed(x);
    std::vector<double> y = x;
    y[3] = std::nextafter(y[3], 10.0);
    CHECK(problem.plannerSeed(y) != seed);
    problem.setRunSeed(8);
    CHECK(problem.plannerSeed(x) != seed);

    // The densest, widest lattices give the longest feasible paths; still below the penalty.
    LatticeRoadmapProblem wide(crossScenario(2), defaults());
    int feasible = 0;
    for (const auto &[b, h] : {std::pair{1.0, 5.0}, std::pair{6.0, 5.0}, std::pair{1.0, 0.5}})
    {
        const Evaluation e = wide.evaluate(uniformX(2, b, h));
        feasible += e.feasible ? 1 : 0;
        CHECK((e.cost < wide.penaltyBase()) == e.feasible);
    }
    CHECK(feasible > 0);
}

TEST_CASE("lattice problem: penalties grade failures above every feasible cost", "[problem]")
{
    // Planner failure: one iteration cannot bring four robots to their goals.
    ParamSet tight = defaults();
    tight.set("iterations", "1");
    const LatticeRoadmapProblem oneStep(crossScenario(4), tight);
    const Evaluation failed = oneStep.evaluate(uniformX(4, 3.0, 1.5));
    CHECK_FALSE(failed.feasible);
    CHECK(failed.cost >= oneStep.penaltyBase());
    CHECK(failed.metrics.at("connected") == 1.0);
    CHECK(failed.metrics.at("remaining_arc") > 0.0);

    // More planning gets further: a lower (or feasible) cost.
    ParamSet some = defaults();
    some.set("iterations", "5");
    const LatticeRoadmapProblem fiveSteps(crossScenario(4), some);
    CHECK(fiveSteps.evaluate(uniformX(4, 3.0, 1.5)).cost < failed.cost);

    // A lattice that cannot reach its goal is graded worst.
    Scenario walled = crossScenario(2);
    walled.map.obstacles.push_back({{40.0, 26.0}, {40.05, 26.0}, {40.05, 28.0}, {40.0, 28.0}});
    const LatticeRoadmapProblem blocked(walled, tight);
    const Evaluation disconnected = blocked.evaluate(uniformX(2, 6.0, 0.5));
    CHECK_FALSE(disconnected.feasible);
    CHECK(disconnected.metrics.at("connected") == 0.0);
    const Evaluation stuck = blocked.evaluate(uniformX(2, 3.0, 1.5)); // h = 1.5 passes the wall
    CHECK(stuck.metrics.at("connected") == 1.0);
    CHECK(disconnected.cost > stuck.cost);
    CHECK(stuck.cost >= blocked.penaltyBase());
}

TEST_CASE("lattice problem: concurrent evaluations equal sequential ones", "[problem]")
{
    const LatticeRoadmapProblem problem(crossScenario(4), defaults());
    const std::vector<std::vector<double>> xs{uniformX(4, 2.0, 1.0), uniformX(4, 3.0, 1.5), uniformX(4, 4.5, 2.5),
                                              uniformX(4, 5.5, 0.7)};
    std::vector<double> sequential;
    for (const auto &x : xs)
        sequential.push_back(problem.evaluate(x).cost);
    std::vector<std::future<double>> futures;
    for (const auto &x : xs)
        futures.push_back(std::async(std::launch::async, [&problem, x] { return problem.evaluate(x).cost; }));
    for (std::size_t k = 0; k < xs.size(); ++k)
        CHECK(futures[k].get() == sequential[k]);
}

TEST_CASE("lattice problem: time objectives, retimed, every measure, bad objective and w refused",
          "[problem][objective]")
{
    const std::vector<double> x{2.5, 1.0, 3.5, 2.0, 2.0, 1.5, 4.0, 0.8};
    LatticeRoadmapProblem byLength(crossScenario(4), defaults());
    byLength.setRunSeed(7);
    const Evaluation length = byLength.evaluate(x);
    REQUIRE(length.feasible);
    CHECK(length.cost == length.metrics.at("sum_length"));
    CHECK(length.metrics.at("retimed") == 0.0); // the paper's objective keeps synchronized steps
    for (const char *measure : {"sum_length", "makespan", "flowtime", "delay", "waits", "min_clearance"})
        CHECK(length.metrics.count(measure) == 1);
    CHECK(length.metrics.at("flowtime") <= 4.0 * length.metrics.at("makespan") + 1e-9);

    for (const std::string name : {"makespan", "flowtime", "delay", "weighted"})
    {
        ParamSet p = defaults();
        p.set("objective", name);
        p.set("w", "0.5");
        p.set("seed", "none"); // dRRT*'s own plan, retimed (auto would seed it with PP's)
        LatticeRoadmapProblem problem(crossScenario(4), p);
        problem.setRunSeed(7);
        const Evaluation e = problem.evaluate(x);
        INFO(name);
        REQUIRE(e.feasible);
        CHECK(e.metrics.at("retimed") == 1.0);
        CHECK(e.cost < problem.penaltyBase());
        CHECK(problem.evaluate(x).cost == e.cost); // deterministic in (run seed, x)
        const LatticePlan plan = problem.plan(x);
        REQUIRE(plan.solved);
        if (name == "makespan")
            CHECK(e.cost == e.metrics.at("makespan"));
        if (name == "flowtime")
            CHECK(e.cost == e.metrics.at("flowtime"));
        if (name == "delay")
        {
            // Against the reference routes driven at top speed (the next test: whatever the lattices).
            const auto &robots = problem.planner().scenario().robots;
            double routes = 0.0;
            for (std::size_t i = 0; i < robots.size(); ++i)
                routes += problem.planner().references()[i].length() / robots[i].maxSpeed;
            CHECK(plan.freeFlow == Approx(routes));
            CHECK(e.cost == Approx(e.metrics.at("flowtime") - routes));
            CHECK(e.metrics.at("lower_bound") <= e.cost + 1e-9);
        }
        if (name == "weighted")
            CHECK(e.cost == Approx(e.metrics.at("sum_length") + 0.5 * e.metrics.at("flowtime")));
        // The plan handed on (OptimizerPlanner's path) replays the retimed trajectories.
        const auto replay = buildTrajectories(problem.planner().scenario().robots, plan.steps);
        const ValidationReport r = validateTrajectories(problem.planner().scenario(), replay);
        CHECK(r.valid);
        CHECK(r.makespan <= e.metrics.at("makespan") + 1e-6);
    }

    ParamSet p = defaults();
    CHECK_THROWS_WITH(p.set("objective", "fastest"), Catch::Contains("length|makespan|flowtime|delay|weighted"));
    CHECK_THROWS_AS(p.set("w", "-1"), ParamError);
    CHECK_THROWS_WITH(p.set("w", "-1"), Catch::Contains("w") && Catch::Contains("[0, 1000]"));
    CHECK_THROWS_AS(registry().create("lattice:scenario=paper-1,objective=fastest"), ParamError);
}

TEST_CASE("lattice problem: delay's free-flow baseline does not depend on x", "[lattice][objective]")
{
    // paper-5's routes turn, so lattices of other b, h have shortest paths of other lengths; a
    // baseline taken from them would pay RADES for choosing long lattices.
    ParamSet p = defaults();
    p.set("scenario", "paper-5");
    p.set("objective", "delay");
    p.set("seed", "none");
    p.set("iterations", "50");
    const LatticeRoadmapProblem problem(p);
    const auto &robots = problem.planner().scenario().robots;
    double routes = 0.0;
    for (std::size_t i = 0; i < robots.size(); ++i)
        routes += problem.planner().references()[i].length() / robots[i].maxSpeed;
    auto shortest = [&](const LatticePlan &q)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < robots.size(); ++i)
            sum += q.roadmaps[i]->costToGo()[q.roadmaps[i]->start()] / robots[i].maxSpeed;
        return sum;
    };
    const LatticePlan narrow = problem.plan(uniformX(robots.size(), 1.5, 0.8));
    const LatticePlan wide = problem.plan(uniformX(robots.size(), 5.0, 4.0));
    REQUIRE(shortest(narrow) != Approx(shortest(wide)));
    CHECK(narrow.freeFlow == Approx(routes));
    CHECK(wide.freeFlow == narrow.freeFlow);
    for (const LatticePlan *q : {&narrow, &wide})
        if (q->solved)
            CHECK(q->cost == Approx(q->validation.flowtime - routes));
}
