// DESPS: after more than Q consecutive failures a target takes its parents from the archive of
// successful trials.

#include "DeTestSupport.h"

#include <catch2/catch.hpp>

using namespace junction;

namespace
{
    /** True when u differs from reference in at most one coordinate, taken from one of donors. */
    bool referenceExceptOneFrom(const test::Point &u, const test::Point &reference,
                                const std::vector<test::Point> &donors)
    {
        for (const auto &donor : donors)
            if (test::referenceExceptOne(u, reference, donor))
                return true;
        return false;
    }
} // namespace

TEST_CASE("desps: stagnated targets take reference and donors from the archive", "[desps]")
{
    // Initial point k has cost 10 - k (sorted rank r is point 9 - r, archive slot k is point k).
    // Generation 1: target 0's trial wins with cost 0; it replaces x_0 (point 9) and archive
    // slot 0 (point 0). Nothing else ever succeeds. CR = 0 and F = 0: a trial is its reference
    // vector except the jrand coordinate, which comes from donor r1.
    const std::size_t np = 10;
    std::vector<double> script;
    for (std::size_t k = 0; k < np; ++k)
        script.push_back(double(np - k));
    script.push_back(0.0);
    const test::ScriptedProblem problem(4, -1.0, 1.0, test::initialThenInfinite(script));
    const std::size_t generations = 40;
    const auto points = test::evaluatedPoints("desps:F=0,CR=0,Q=1", problem, np * (1 + generations));
    REQUIRE(points.size() == np * (1 + generations));

    const test::Point &success = points[np];
    std::vector<test::Point> archive(points.begin(), points.begin() + np);
    archive[0] = success;
    std::vector<test::Point> population = {success};
    for (std::size_t r = 1; r < np; ++r)
        population.push_back(points[np - 1 - r]);

    // Counters: target 0 succeeded in generation 1, the others failed. They exceed Q = 1 from
    // generation 3 on (targets 1..9) and from generation 4 on (target 0).
    for (std::size_t g = 2; g <= generations; ++g)
        for (std::size_t i = 0; i < np; ++i)
        {
            INFO("generation " << g << ", target " << i);
            const auto &trial = points[g * np + i];
            const bool stagnated = g >= (i == 0 ? 4u : 3u);
            std::vector<test::Point> donors = stagnated ? archive : population;
            donors.erase(donors.begin() + static_cast<std::ptrdiff_t>(i)); // r1 != i
            CHECK(referenceExceptOneFrom(trial, stagnated ? archive[i] : population[i], donors));
        }
}

TEST_CASE("desps: parameters, determinism and convergence", "[desps]")
{
    CHECK_THROWS_AS(test::optimizers().create("desps:NP=3"), ParamError);
    const test::ScriptedProblem problem = test::sphereProblem(5);
    CHECK(test::sameRunTwice("desps", problem, 1000, 3));
    CHECK(test::bestCost("desps:Q=5", problem, 5000, 3) < 1e-2);
}
