// The paper's protocol keeps its records while dRRT* gains options (objective, seed): the default
// lattice problem gives the same best cost as before, bit for bit.

#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/problems/lattice/Solve.h"

#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::problems;

TEST_CASE("the default lattice problem (length, no seed) keeps the paper's record: paper-6, RADES, 300 "
          "evaluations, seed 1",
          "[paper][seed]")
{
    ParamSet params = LatticeRoadmapProblem::parameters();
    params.set("scenario", "paper-6");
    LatticeRoadmapProblem problem(planners::resolveScenario("paper-6", planners::referencePlanner()), params);
    Registry<Optimizer> optimizers("optimizer");
    registerBuiltinOptimizers(optimizers);
    SolveSettings settings;
    settings.budget = 300;
    settings.seed = 1;
    const SolveResult result = solve(problem, *optimizers.create("rades"), settings);
    REQUIRE(result.feasible);
    CHECK(result.optimization.cost == 235.06512076685175); // docs/results/time-aware/README.md
    CHECK(result.metrics.count("seed_solved") == 0);       // a default record has no seed fields
}

TEST_CASE("the retiming's fast paths keep the delay objective's records: paper-5, RADES, 40 evaluations, seed 1",
          "[paper][retiming]")
{
    // The figures before the retiming memo and its sweep shortcuts (issue 11): the same candidates
    // are retimed to the same executions, so the best cost and the measures are bit-equal.
    ParamSet params = LatticeRoadmapProblem::parameters();
    params.set("scenario", "paper-5");
    params.set("objective", "delay");
    params.set("seed", "none");
    LatticeRoadmapProblem problem(planners::resolveScenario("paper-5", planners::referencePlanner()), params);
    Registry<Optimizer> optimizers("optimizer");
    registerBuiltinOptimizers(optimizers);
    SolveSettings settings;
    settings.budget = 40;
    settings.seed = 1;
    const SolveResult result = solve(problem, *optimizers.create("rades"), settings);
    REQUIRE(result.feasible);
    CHECK(result.optimization.cost == 23.296559915914656);
    CHECK(result.metrics.at("sum_length") == 208.7909733427806);
    CHECK(result.metrics.at("makespan") == 45.42192174505806);
}
