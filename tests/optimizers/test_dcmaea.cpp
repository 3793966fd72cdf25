// DCMAEA: the mixing weight schedule and the hybrid mutant, plus a long run that must stay
// finite.

#include "DeTestSupport.h"
#include "junction/optimizers/de/Dcmaea.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("dcmaea: the mixing weight grows linearly from 0.5 to 1 over the budget", "[dcmaea]")
{
    CHECK(dcmaeaMixingWeight(0, 300) == 0.5);
    CHECK(dcmaeaMixingWeight(150, 300) == 0.75);
    CHECK(dcmaeaMixingWeight(300, 300) == 1.0);
    CHECK(dcmaeaMixingWeight(60, 300) == Approx(0.6));
    for (std::size_t fes = 1; fes <= 300; ++fes)
        CHECK(dcmaeaMixingWeight(fes, 300) - dcmaeaMixingWeight(fes - 1, 300) == Approx(0.5 / 300.0));
}

TEST_CASE("dcmaea: the mutant blends the CMA sample and DE/current/1 by P", "[dcmaea]")
{
    const std::vector<double> mean = {1.0, 2.0}, x = {3.0, -1.0}, a = {0.5, 0.5}, b = {0.0, 1.5}, step = {0.2, -0.4};
    // P = 1: pure DE/current/1, x + F (a - b).
    CHECK(dcmaeaMutant(1.0, mean, x, a, b, 0.8, step) == de::Point{3.0 + 0.8 * 0.5, -1.0 + 0.8 * -1.0});
    // P = 0.5: half the mean plus half of x + F (a - b) plus half the CMA step.
    const de::Point v = dcmaeaMutant(0.5, mean, x, a, b, 0.8, step);
    CHECK(v[0] == Approx(0.5 * 1.0 + 0.5 * 3.0 + 0.5 * 0.8 * 0.5 + 0.5 * 0.2));
    CHECK(v[1] == Approx(0.5 * 2.0 + 0.5 * -1.0 + 0.5 * 0.8 * -1.0 + 0.5 * -0.4));
}

TEST_CASE("dcmaea: a long run on a collapsing population stays finite and converges", "[dcmaea]")
{
    // 2-D sphere, 30,000 FEs = 3,000 generations: long enough for sigma and C to collapse.
    const test::ScriptedProblem problem = test::sphereProblem(2);
    ObservedProblem observed(problem, 30000);
    Rng rng(6);
    const auto result = test::optimizers().create("dcmaea")->minimize(observed, rng);
    CHECK(result.evaluations == 30000);
    CHECK(result.cost < 1e-8);
}

TEST_CASE("dcmaea: infinite costs on half the box do not break the model", "[dcmaea]")
{
    const test::ScriptedProblem problem = test::halfInfiniteSphere(4);
    ObservedProblem observed(problem, 3000);
    Rng rng(2);
    const auto result = test::optimizers().create("dcmaea")->minimize(observed, rng);
    CHECK(std::isfinite(result.cost));
    CHECK(result.cost < 0.1);
}

TEST_CASE("dcmaea: parameters and determinism", "[dcmaea]")
{
    CHECK_THROWS_AS(test::optimizers().create("dcmaea:NP=2"), ParamError);
    CHECK_NOTHROW(test::optimizers().create("dcmaea:NP=3"));
    const test::ScriptedProblem problem = test::sphereProblem(5);
    CHECK(test::sameRunTwice("dcmaea", problem, 1000, 5));
}
