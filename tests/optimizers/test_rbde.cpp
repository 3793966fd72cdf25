// RBDE: all three donors drawn by linear ranking on the sorted population.

#include "DeTestSupport.h"
#include "junction/optimizers/de/DeOperators.h"

#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("rbde: ranked draws that exclude the target follow the renormalised ranking law", "[rbde]")
{
    // One draw excluding rank i: P(k) / (1 - P(i)) for k != i.
    const de::RankSampler ranks(10, 2.0, de::RankFormula::Linear);
    const std::vector<double> p = ranks.probabilities();
    Rng rng(99);
    for (std::size_t i : {0, 4, 9})
    {
        INFO("excluded rank " << i);
        std::vector<std::size_t> counts(10, 0);
        for (int s = 0; s < 50000; ++s)
            ++counts[de::drawDistinct<1>([&] { return ranks(rng); }, {i})[0]];
        std::vector<double> expected = p;
        expected[i] = 0.0;
        for (double &e : expected)
            e /= 1.0 - p[i];
        CHECK(test::chiSquare(counts, expected) < 26.12); // 8 dof, P = 0.001
    }
}

TEST_CASE("rbde: the base vector is drawn by rank from the sorted population", "[rbde]")
{
    // Initial point k has cost 10 - k, so sorted rank r is initial point 9 - r; every trial fails,
    // so the population stays sorted the same way. F = 0 and CR = 1 make the trial x_r1.
    std::vector<double> costs;
    for (int k = 0; k < 10; ++k)
        costs.push_back(10.0 - k);
    const std::size_t np = costs.size();
    const auto counts = test::baseCounts("rbde:F=0,CR=1", costs, 3000);
    const std::vector<double> p = de::RankSampler(np, 2.0, de::RankFormula::Linear).probabilities();
    double chi = 0.0;
    for (std::size_t i = 0; i < np; ++i)
    {
        INFO("target rank " << i);
        CHECK(counts[i][np] == 0);
        std::vector<std::size_t> byRank(np);
        for (std::size_t r = 0; r < np; ++r)
            byRank[r] = counts[i][np - 1 - r];
        std::vector<double> expected(np);
        for (std::size_t r = 0; r < np; ++r)
            expected[r] = r == i ? 0.0 : p[r] / (1.0 - p[i]);
        chi += test::chiSquare(byRank, expected);
    }
    // The base r1 is the first ranked draw, excluding only i: 10 x 8 dof, P(chi2 > 124.84) = 0.001.
    CHECK(chi < 124.84);
}

TEST_CASE("rbde: parameters are validated", "[rbde]")
{
    CHECK_THROWS_WITH(test::optimizers().create("rbde:beta=1"), Catch::Contains("beta > 1"));
    // beta = 3 at NP = 10 reaches ranks 0..4 only: enough for four distinct indices.
    CHECK_NOTHROW(test::optimizers().create("rbde:beta=3"));
    // beta = 5 reaches ranks below 10 / 4 = 2.5: only three.
    CHECK_THROWS_WITH(test::optimizers().create("rbde:beta=5"), Catch::Contains("4 distinct"));
    CHECK_THROWS_AS(test::optimizers().create("rbde:NP=3"), ParamError);
}

TEST_CASE("rbde: same seed, same run, converges on a sphere", "[rbde]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5);
    CHECK(test::sameRunTwice("rbde", problem, 1000, 8));
    CHECK(test::bestCost("rbde", problem, 5000, 8) < 1e-2);
}
