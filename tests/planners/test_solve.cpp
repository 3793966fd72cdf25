// The solve use case as a library function: what `junction solve` and OptimizerPlanner both call.

#include "UniformPoints.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/problems/lattice/Solve.h"

#include <catch2/catch.hpp>
#include <chrono>

using namespace junction;
using namespace junction::problems;

namespace
{
    LatticeRoadmapProblem paperProblem(const std::string &scenario)
    {
        ParamSet params = LatticeRoadmapProblem::parameters();
        params.set("scenario", scenario);
        return LatticeRoadmapProblem(planners::resolveScenario(scenario, planners::referencePlanner()), params);
    }
} // namespace

TEST_CASE("solve: the best feasible evaluation becomes a validated solution, reproducibly", "[solve]")
{
    LatticeRoadmapProblem problem = paperProblem("paper-3");
    const test::UniformPoints optimizer(ParamSet("uniform"));
    SolveSettings settings;
    settings.budget = 12;
    settings.seed = 5;
    std::size_t calls = 0;
    settings.listener = [&](const ObservedProblem &) { ++calls; };
    settings.extra = {{"note", "from the test"}};
    const SolveResult a = solve(problem, optimizer, settings);

    CHECK(calls == 12);
    CHECK(a.optimization.evaluations == 12);
    REQUIRE(a.feasible);
    CHECK(a.check.valid);
    CHECK(a.solution.cost == a.optimization.cost);
    CHECK(a.plan.cost == a.optimization.cost);
    CHECK(a.trace.back() == a.optimization.cost);
    CHECK(a.solution.extra["note"] == "from the test");
    CHECK(a.solution.extra["evaluations"] == 12);
    // The kept plan is the evaluation's own: re-planning its x with its seed gives the same cost.
    CHECK(problem.plan(a.optimization.x).cost == a.plan.cost);
    const planners::Solution back = planners::solutionFromJson(nlohmann::json::parse(a.solutionText), "text");
    CHECK(back.robots.size() == problem.planner().scenario().robots.size());

    const SolveResult b = solve(problem, optimizer, settings);
    CHECK(b.optimization.x == a.optimization.x);
    CHECK(b.solution.cost == a.solution.cost);
    // The whole plan, not only its cost (the metrics hold a wall time, so the texts differ there).
    CHECK(planners::solutionToJson(b.solution)["robots"] == planners::solutionToJson(a.solution)["robots"]);
}

TEST_CASE("solve: under a time objective the final plan's final runs go at full speed, the search's plan "
          "otherwise",
          "[solve]")
{
    // paper-5 under delay, seeded by PP: the kept plans are PP's, rounded up to its 0.25 time step.
    ParamSet params = LatticeRoadmapProblem::parameters();
    params.set("scenario", "paper-5");
    params.set("objective", "delay");
    LatticeRoadmapProblem problem(planners::resolveScenario("paper-5", planners::referencePlanner()), params);
    const test::UniformPoints optimizer(ParamSet("uniform"));
    SolveSettings settings;
    settings.budget = 6;
    settings.seed = 3;
    const SolveResult solved = solve(problem, optimizer, settings);
    REQUIRE(solved.feasible);
    CHECK(solved.check.valid);
    const LatticePlan searched = problem.plan(solved.optimization.x); // the evaluation's own plan
    CHECK(searched.cost == solved.optimization.cost);
    REQUIRE(solved.plan.finalRunsTightened > 0);
    CHECK(solved.plan.cost < solved.optimization.cost);
    CHECK(solved.solution.cost == solved.plan.cost);
    CHECK(solved.plan.cost == Approx(solved.plan.validation.flowtime - solved.plan.freeFlow));
    CHECK(solved.check.totalLength == Approx(searched.validation.totalLength)); // the same paths
    CHECK(solved.check.makespan <= searched.validation.makespan);
    CHECK(solved.metrics.at("flowtime") == searched.validation.flowtime); // metrics stay the evaluation's

    // The paper's objective: the plan handed out is the search's.
    LatticeRoadmapProblem length = paperProblem("paper-5");
    const SolveResult paper = solve(length, optimizer, settings);
    REQUIRE(paper.feasible);
    CHECK(paper.plan.finalRunsTightened == 0);
    CHECK(paper.plan.cost == paper.optimization.cost);
}

TEST_CASE("solve: a stop request ends the search as a spent budget", "[solve]")
{
    LatticeRoadmapProblem problem = paperProblem("paper-1");
    const test::UniformPoints optimizer(ParamSet("uniform"));
    SolveSettings settings;
    settings.budget = 50;
    std::size_t calls = 0;
    settings.listener = [&](const ObservedProblem &) { ++calls; };
    settings.stop = [&] { return calls >= 3; };
    const SolveResult r = solve(problem, optimizer, settings);
    CHECK(r.optimization.evaluations == 3);
    CHECK(r.feasible); // paper-1 is solved at every x
}

TEST_CASE("solve: two separable robots on a 100 km map are solved as on a 60 m map (issue 15, repro 8)", "[solve]")
{
    // Before: reported infeasible after 21 s and 347 MB. The reference planner plans around the
    // trips, and the lattices and dRRT* follow the references, not the map.
    const std::string robots = "robots: [{id: a, start: [10, 10, 0], goal: [50, 10, 0]}, "
                               "{id: b, start: [10, 30, 0], goal: [50, 30, 0]}]}";
    auto solved = [&](const std::string &size)
    {
        const planners::Scenario s = planners::parseScenario("{name: far, map: {size: " + size + "}, " + robots,
                                                             "far.yaml", planners::referencePlanner());
        ParamSet params = LatticeRoadmapProblem::parameters();
        params.set("scenario", "paper-1"); // the scenario object below is the one planned
        LatticeRoadmapProblem problem(s, params);
        const test::UniformPoints optimizer(ParamSet("uniform"));
        SolveSettings settings;
        settings.budget = 5;
        const auto start = std::chrono::steady_clock::now();
        SolveResult r = solve(problem, optimizer, settings);
        return std::make_pair(std::move(r),
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
    const auto [small, smallSeconds] = solved("60");
    const auto [large, largeSeconds] = solved("100000");
    REQUIRE(small.feasible);
    REQUIRE(large.feasible);
    CHECK(large.solution.cost == Approx(small.solution.cost));
    CHECK(large.solution.cost == Approx(80.0)); // two straight 40 m trips
    CHECK(largeSeconds < 3.0 * smallSeconds + 1.0);
}
