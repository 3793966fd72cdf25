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
