// UMS-SHADE: SHADE's success-history memory (weighted Lehmer mean) and the Lipschitz
// underestimate that picks which of the three trials is evaluated.

#include "DeTestSupport.h"
#include "junction/optimizers/de/UmsShade.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("ums-shade: improvement weights and the weighted Lehmer mean", "[ums-shade]")
{
    const std::vector<double> w = improvementWeights(std::vector<double>{1.0, 3.0});
    CHECK(w == std::vector<double>{0.25, 0.75});
    // (0.25 * 0.5^2 + 0.75 * 1^2) / (0.25 * 0.5 + 0.75 * 1) = 0.8125 / 0.875
    CHECK(weightedLehmerMean(std::vector<double>{0.5, 1.0}, w) == Approx(0.8125 / 0.875));
    // An infinite improvement (a finite trial beat an infinite parent) takes all the weight.
    CHECK(improvementWeights(std::vector<double>{test::inf, 2.0, test::inf}) == std::vector<double>{0.5, 0.0, 0.5});
    CHECK(improvementWeights(std::vector<double>{0.0, 0.0}) == std::vector<double>{0.5, 0.5});
}

TEST_CASE("ums-shade: the memory update writes one slot and advances cyclically", "[ums-shade]")
{
    ShadeMemory memory(2, 0.5, 0.7);
    memory.update({}, {}, {}); // no success: nothing changes
    CHECK(memory.position() == 0);
    CHECK(memory.f() == std::vector<double>{0.7, 0.7});

    memory.update(std::vector<double>{0.2, 0.8}, std::vector<double>{0.5, 1.0}, std::vector<double>{1.0, 3.0});
    CHECK(memory.cr()[0] == Approx(0.25 * 0.2 + 0.75 * 0.8)); // weighted arithmetic mean
    CHECK(memory.f()[0] == Approx(0.8125 / 0.875));           // weighted Lehmer mean
    CHECK(memory.cr()[1] == 0.5);
    CHECK(memory.position() == 1);

    memory.update(std::vector<double>{0.1}, std::vector<double>{0.3}, std::vector<double>{5.0});
    CHECK(memory.cr()[1] == Approx(0.1));
    CHECK(memory.f()[1] == Approx(0.3));
    CHECK(memory.position() == 0); // wrapped
}

TEST_CASE("ums-shade: sampled CR and F follow the memory", "[ums-shade]")
{
    const ShadeMemory memory(3, 0.5, 0.7);
    Rng rng(12);
    const int n = 40000;
    int belowLocation = 0;
    double crSum = 0.0;
    for (int k = 0; k < n; ++k)
    {
        const auto s = memory.sample(rng);
        REQUIRE(s.cr >= 0.0);
        REQUIRE(s.cr <= 1.0);
        REQUIRE(s.f > 0.0);
        REQUIRE(s.f <= 1.0);
        crSum += s.cr;
        belowLocation += s.f <= 0.7 ? 1 : 0;
    }
    CHECK(crSum / n == Approx(0.5).margin(0.003));
    // Cauchy(0.7, 0.1) redrawn while <= 0: P(F <= 0.7) = (0.5 - P0) / (1 - P0), P0 = 1/2 - atan(7)/pi.
    const double p0 = 0.5 - std::atan(7.0) / 3.141592653589793;
    CHECK(double(belowLocation) / n == Approx((0.5 - p0) / (1.0 - p0)).margin(0.01));
}

TEST_CASE("ums-shade: the Lipschitz underestimate interpolates members and stays below f", "[ums-shade]")
{
    // f(x) = |x| on [-1, 1], members at -1, 0.5 and 1: the steepest pair (0.5, 1) gives K = 2 per
    // unit of normalised distance, i.e. 1 per unit of x (box width 2), so L stays below |x|.
    const Bounds box{{-1.0}, {1.0}};
    const de::Population pop{{{-1.0}, {0.5}, {1.0}}, {1.0, 0.5, 1.0}};
    const LipschitzUnderestimate model(pop, box);
    REQUIRE(model.usable());
    CHECK(model.slope() == Approx(2.0));
    for (std::size_t k = 0; k < pop.size(); ++k)
        CHECK(model(pop.x[k]) == Approx(pop.f[k]));
    for (int k = 0; k <= 100; ++k)
    {
        const double x = -1.0 + k / 50.0;
        CHECK(model(std::vector<double>{x}) <= std::abs(x) + 1e-12);
    }
    // The candidate nearest the low member is the most promising.
    CHECK(model.mostPromising({{0.95}, {0.4}, {-0.9}}) == 1);
}

TEST_CASE("ums-shade: without two finite members the SHADE trial is evaluated", "[ums-shade]")
{
    const Bounds box{{-1.0}, {1.0}};
    const de::Population allInfinite{{{-1.0}, {0.5}}, {test::inf, test::inf}};
    CHECK_FALSE(LipschitzUnderestimate(allInfinite, box).usable());
    const de::Population oneFinite{{{-1.0}, {0.5}}, {2.0, test::inf}};
    const LipschitzUnderestimate single(oneFinite, box);
    CHECK_FALSE(single.usable());
    CHECK(single.mostPromising({{0.95}, {0.4}}) == 0);
    const de::Population samePoint{{{0.5}, {0.5}}, {2.0, 3.0}};
    CHECK_FALSE(LipschitzUnderestimate(samePoint, box).usable());
}

TEST_CASE("ums-shade: infinite costs, determinism and convergence", "[ums-shade]")
{
    CHECK_THROWS_AS(test::optimizers().create("ums-shade:NP=3"), ParamError);
    const test::ScriptedProblem halfInfinite = test::halfInfiniteSphere(4);
    CHECK(std::isfinite(test::bestCost("ums-shade", halfInfinite, 2000, 3)));
    const test::ScriptedProblem problem = test::sphereProblem(5, 1.3);
    CHECK(test::sameRunTwice("ums-shade", problem, 1000, 5));
    CHECK(test::bestCost("ums-shade", problem, 5000, 5) < 1e-2);
}
