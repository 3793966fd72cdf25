// RADES (Algorithm 1 of the paper): rank-based r1, r2, base vector x_best, the archive branch
// after stagnation, and its parameter checks.

#include "DeTestSupport.h"
#include "junction/optimizers/de/DeOperators.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace junction;
using namespace junction::optimizers;

namespace
{
    constexpr std::size_t np = 10;

    /** Initial costs NP - k: the k-th initial point has rank NP-1-k in the sorted population
        while it sits in archive slot k, so population and archive addresses differ. */
    std::vector<double> reversedCosts()
    {
        std::vector<double> costs;
        for (std::size_t k = 0; k < np; ++k)
            costs.push_back(double(np - k));
        return costs;
    }
} // namespace

TEST_CASE("rades: the linear-ranking formula has the exact distribution (19-2k)/100 at NP=10, beta=2", "[rades]")
{
    const de::RankSampler ranks(np, 2.0, de::RankFormula::Linear);
    const std::vector<double> p = ranks.probabilities();
    for (std::size_t k = 0; k < np; ++k)
        CHECK(p[k] == Approx((19.0 - 2.0 * double(k)) / 100.0).margin(1e-12));
    CHECK(ranks.reachable() == np);

    Rng rng(2024);
    std::vector<std::size_t> counts(np, 0);
    const std::size_t samples = 200000;
    for (std::size_t s = 0; s < samples; ++s)
        ++counts[ranks(rng)];
    std::vector<double> exact;
    for (std::size_t k = 0; k < np; ++k)
        exact.push_back((19.0 - 2.0 * double(k)) / 100.0);
    // 9 degrees of freedom: P(chi2 > 27.88) = 0.001.
    CHECK(test::chiSquare(counts, exact) < 27.88);
}

TEST_CASE("rades: the printed formula (2 beta - 1) reaches only the top two thirds", "[rades]")
{
    const de::RankSampler ranks(np, 2.0, de::RankFormula::Printed);
    const std::vector<double> p = ranks.probabilities();
    CHECK(ranks.reachable() == 7); // floor(10/3 * (2 - sqrt(4 - 4u))) < 20/3
    double sum = 0.0;
    for (double v : p)
        sum += v;
    CHECK(sum == Approx(1.0));
    CHECK(p[0] == Approx(0.15 * 2.0 - 0.15 * 0.15)); // G(0.15) with G(x) = 2x - x^2

    Rng rng(7);
    std::vector<std::size_t> counts(np, 0);
    for (std::size_t s = 0; s < 200000; ++s)
        ++counts[ranks(rng)];
    // 6 degrees of freedom over the 7 reachable ranks: P(chi2 > 22.46) = 0.001.
    CHECK(test::chiSquare(counts, p) < 22.46);
}

TEST_CASE("rades: beta must exceed 1 and leave enough reachable ranks", "[rades]")
{
    CHECK_THROWS_AS(de::RankSampler(np, 1.0, de::RankFormula::Linear), ParamError);
    CHECK_THROWS_WITH(test::optimizers().create("rades:beta=1"), Catch::Contains("beta > 1"));
    // beta = 10 reaches ranks below NP / (beta - 1) = 1.1: only two, but r1, r2 and i need three.
    CHECK_THROWS_WITH(test::optimizers().create("rades:beta=10"), Catch::Contains("3 distinct"));
    CHECK_THROWS_AS(test::optimizers().create("rades:NP=2"), ParamError);
    CHECK_NOTHROW(test::optimizers().create("rades:NP=3"));
}

TEST_CASE("rades: the base vector is x_best", "[rades]")
{
    // F = 0 and CR = 1 make every trial equal to its base vector.
    const std::vector<double> costs = {5, 3, 8, 1, 9, 4, 7, 2, 6, 10};
    const test::ScriptedProblem problem(3, -1.0, 1.0, test::initialThenInfinite(costs));
    const auto points = test::evaluatedPoints("rades:F=0,CR=1", problem, 5 * np);
    REQUIRE(points.size() == 5 * np);
    for (std::size_t k = np; k < points.size(); ++k)
        CHECK(points[k] == points[3]); // the initial point of cost 1
}

TEST_CASE("rades: after more than Q failures a target samples from the archive", "[rades]")
{
    // CR = 0 keeps all but the jrand coordinate of the reference vector; F = 0 makes the mutant
    // the base vector (x_best and A_best are both initial point NP-1 here). Every trial fails.
    const test::ScriptedProblem problem(4, -1.0, 1.0, test::initialThenInfinite(reversedCosts()));
    const std::size_t generations = 6;
    const auto points = test::evaluatedPoints("rades:F=0,CR=0,Q=1", problem, np * (1 + generations));
    REQUIRE(points.size() == np * (1 + generations));
    const auto &best = points[np - 1];
    for (std::size_t g = 1; g <= generations; ++g)
        for (std::size_t i = 0; i < np; ++i)
        {
            INFO("generation " << g << ", target " << i);
            const auto &trial = points[g * np + i];
            const auto &populationReference = points[np - 1 - i]; // sorted rank i
            const auto &archiveReference = points[i];             // archive slot i
            // q_i counts failures before generation g: g - 1, archive branch once q_i > Q = 1.
            if (g - 1 <= 1)
                CHECK(test::referenceExceptOne(trial, populationReference, best));
            else
                CHECK(test::referenceExceptOne(trial, archiveReference, best));
        }
}

TEST_CASE("rades: with the paper's Q=128 and 300 FEs the archive branch never runs", "[rades]")
{
    const test::ScriptedProblem problem(4, -1.0, 1.0, test::initialThenInfinite(reversedCosts()));
    const auto points = test::evaluatedPoints("rades:F=0,CR=0", problem, 300);
    REQUIRE(points.size() == 300);
    for (std::size_t k = np; k < points.size(); ++k)
    {
        const std::size_t i = k % np;
        CHECK(test::referenceExceptOne(points[k], points[np - 1 - i], points[np - 1]));
    }
}

TEST_CASE("rades: an empty archive keeps stagnated targets on the population until it has members", "[rades]")
{
    // No trial succeeds, so the lazily filled archive stays empty and the population branch is used.
    const test::ScriptedProblem problem(4, -1.0, 1.0, test::initialThenInfinite(reversedCosts()));
    const auto points = test::evaluatedPoints("rades:F=0,CR=0,Q=0,archiveInit=empty", problem, 6 * np);
    for (std::size_t k = np; k < points.size(); ++k)
        CHECK(test::referenceExceptOne(points[k], points[np - 1 - k % np], points[np - 1]));
}

TEST_CASE("rades: the archive holds the successful trials, stagnated targets use A_best", "[rades]")
{
    // An initially empty archive receives generation 1's two successes: targets 5 and 6 beat their
    // parents (costs 6 and 7) with 5.5 and 6.5, worse than x_best (cost 1), so A_best != x_best.
    // Everything else fails. With Q = 0 the failed targets use the archive in generation 2.
    std::vector<double> script = reversedCosts();
    script.resize(2 * np, test::inf);
    script[np + 5] = 5.5;
    script[np + 6] = 6.5;
    const test::ScriptedProblem problem(4, -1.0, 1.0, test::initialThenInfinite(script));
    const auto points = test::evaluatedPoints("rades:F=0,CR=0,Q=0,archiveInit=empty", problem, 3 * np);
    REQUIRE(points.size() == 3 * np);
    const auto &xBest = points[np - 1];
    const auto &u5 = points[np + 5]; // archive slot 0 and A_best
    const auto &u6 = points[np + 6]; // archive slot 1
    REQUIRE(u5 != xBest);
    for (std::size_t i = 0; i < np; ++i)
    {
        INFO("target " << i);
        const auto &trial = points[2 * np + i];
        if (i == 5 || i == 6) // succeeded, so q_i = 0: population branch around x_i (sorted rank i)
            CHECK(test::referenceExceptOne(trial, i == 5 ? u5 : u6, xBest));
        else // reference archive slot i mod 2, mutant A_best
            CHECK(test::referenceExceptOne(trial, i % 2 == 0 ? u5 : u6, u5));
    }
}

TEST_CASE("rades: same seed, same run, finds the optimum region of a sphere", "[rades]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5);
    CHECK(test::sameRunTwice("rades", problem, 2000, 4));
    CHECK(test::bestCost("rades", problem, 3000, 4) < 1e-3);
}
