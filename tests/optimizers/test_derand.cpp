// DERAND (DE/rand/1/bin): uniform donors distinct from the target.

#include "DeTestSupport.h"

#include <catch2/catch.hpp>

using namespace junction;

TEST_CASE("derand: the base vector is uniform over the members other than the target", "[derand]")
{
    // The population is never sorted, so target i is initial point i throughout.
    const std::vector<double> costs = {5, 3, 8, 1, 9, 4, 7, 2, 6, 10};
    const std::size_t np = costs.size();
    const auto counts = test::baseCounts("derand:F=0,CR=1", costs, 2000);
    double chi = 0.0;
    for (std::size_t i = 0; i < np; ++i)
    {
        INFO("target " << i);
        CHECK(counts[i][np] == 0); // every trial is one of the initial points
        std::vector<double> p(np, 1.0 / double(np - 1));
        p[i] = 0.0; // r1 != i
        chi += test::chiSquare({counts[i].begin(), counts[i].end() - 1}, p);
    }
    // 10 targets x 8 degrees of freedom: P(chi2 > 124.84) = 0.001.
    CHECK(chi < 124.84);
}

TEST_CASE("derand: NP must leave three donors besides the target", "[derand]")
{
    CHECK_THROWS_AS(test::optimizers().create("derand:NP=3"), ParamError);
    CHECK_NOTHROW(test::optimizers().create("derand:NP=4"));
}

TEST_CASE("derand: same seed, same run, converges on a sphere", "[derand]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5);
    CHECK(test::sameRunTwice("derand", problem, 1000, 8));
    CHECK(test::bestCost("derand", problem, 5000, 8) < 1e-2);
}
