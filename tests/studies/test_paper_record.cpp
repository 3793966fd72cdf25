// The paper's protocol keeps its records while dRRT* gains options (objective, seed): the default
// lattice problem gives the same best cost as before, bit for bit.

#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/problems/lattice/Solve.h"

#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::problems;

namespace
{
    /** RADES, seed 1, on the lattice problem of a built-in scenario with the given parameters. */
    SolveResult radesOn(const std::string &scenario, const std::vector<std::pair<std::string, std::string>> &set,
                        std::size_t budget)
    {
        ParamSet params = LatticeRoadmapProblem::parameters();
        params.set("scenario", scenario);
        for (const auto &[key, value] : set)
            params.set(key, value);
        LatticeRoadmapProblem problem(planners::resolveScenario(scenario, planners::referencePlanner()), params);
        Registry<Optimizer> optimizers("optimizer");
        registerBuiltinOptimizers(optimizers);
        SolveSettings settings;
        settings.budget = budget;
        settings.seed = 1;
        return solve(problem, *optimizers.create("rades"), settings);
    }
} // namespace

TEST_CASE("the default lattice problem (length, no seed) keeps the paper's record: paper-6, RADES, 300 "
          "evaluations, seed 1",
          "[paper][seed]")
{
    const SolveResult result = radesOn("paper-6", {}, 300);
    REQUIRE(result.feasible);
    CHECK(result.optimization.cost == 235.06512076685175); // docs/results/time-aware/README.md
    CHECK(result.metrics.count("seed_solved") == 0);       // a default record has no seed fields
}

TEST_CASE("the retiming's fast paths keep the delay objective's records: paper-5, RADES, 40 evaluations, seed 1",
          "[paper][retiming]")
{
    // Pinned after the retiming memo and its sweep shortcuts (issue 11), which kept every execution
    // bit-equal, and re-pinned when delay's baseline became the reference routes: delay now ranks
    // as flowtime, so the flowtime run picks the same x and plan, at flowtime - sum_i d_i / v_i.
    const SolveResult result = radesOn("paper-5", {{"objective", "delay"}, {"seed", "none"}}, 40);
    REQUIRE(result.feasible);
    CHECK(result.optimization.cost == 15.143776505158684);
    CHECK(result.metrics.at("sum_length") == 202.73662053176685);
    CHECK(result.metrics.at("makespan") == 41.314030019841134);
    const SolveResult flowtime = radesOn("paper-5", {{"objective", "flowtime"}, {"seed", "none"}}, 40);
    CHECK(flowtime.optimization.x == result.optimization.x);
    CHECK(flowtime.metrics.at("sum_length") == result.metrics.at("sum_length"));
    CHECK(flowtime.optimization.cost == Approx(result.optimization.cost + 205.68604643487356));
}
