// BETACODE: beta-distributed opposites stay in their interval, follow their mode, change only
// part of the coordinates, and switch from far to near by diversity.

#include "DeTestSupport.h"
#include "junction/optimizers/de/Opposition.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("betacode: beta samples have the right mean and variance", "[betacode]")
{
    Rng rng(5);
    const int n = 40000;
    double sum = 0.0, sq = 0.0;
    for (int k = 0; k < n; ++k)
    {
        const double b = de::sampleBeta(rng, 3.0, 5.0);
        REQUIRE(b >= 0.0);
        REQUIRE(b <= 1.0);
        sum += b;
        sq += b * b;
    }
    const double mean = sum / n;
    const double variance = sq / n - mean * mean;
    CHECK(mean == Approx(0.375).margin(0.004));            // a / (a + b); sd of the mean 0.0008
    CHECK(variance == Approx(15.0 / 576.0).margin(0.001)); // ab / ((a+b)^2 (a+b+1))
    CHECK_THROWS_AS(de::sampleBeta(rng, 0.5, 2.0), std::invalid_argument);
}

TEST_CASE("betacode: beta opposites stay inside the interval", "[betacode]")
{
    Rng rng(17);
    const de::Interval interval{{-3.0, 0.0, 2.0}, {-1.0, 1e-9, 2.0}}; // the last dimension has zero width
    for (double kappa : {2.0, 10.0, 1e6})
        for (auto mode : {de::OppositionMode::Far, de::OppositionMode::Near})
            for (int k = 0; k < 500; ++k)
            {
                const de::Point x = {k % 3 == 0 ? -3.0 : (k % 3 == 1 ? -1.0 : rng.uniform(-3.0, -1.0)),
                                     rng.uniform(0.0, 1e-9), 2.0};
                const de::Point o = de::betaOpposite(x, interval, mode, kappa, 1.0, rng);
                REQUIRE(interval.contains(o));
                CHECK(o[2] == 2.0);
            }
}

TEST_CASE("betacode: far opposites centre on 1 - y, near ones between y and the middle", "[betacode]")
{
    Rng rng(23);
    const de::Interval unit{{0.0}, {1.0}};
    const double kappa = 10.0;
    for (double y : {0.1, 0.3, 0.8})
    {
        double far = 0.0, near = 0.0;
        const int n = 20000;
        for (int k = 0; k < n; ++k)
        {
            far += de::betaOpposite(std::vector<double>{y}, unit, de::OppositionMode::Far, kappa, 1.0, rng)[0];
            near += de::betaOpposite(std::vector<double>{y}, unit, de::OppositionMode::Near, kappa, 1.0, rng)[0];
        }
        // Mean of Beta(1 + m (kappa-2), 1 + (1-m)(kappa-2)) is (1 + m (kappa-2)) / kappa.
        const double mFar = 1.0 - y, mNear = 0.5 * (y + 0.5);
        INFO("y = " << y);
        CHECK(far / n == Approx((1.0 + mFar * (kappa - 2.0)) / kappa).margin(0.005));
        CHECK(near / n == Approx((1.0 + mNear * (kappa - 2.0)) / kappa).margin(0.005));
    }
}

TEST_CASE("betacode: with dimensionRate 0 an opposite changes exactly one coordinate", "[betacode]")
{
    Rng rng(4);
    const de::Interval box{std::vector<double>(6, 0.0), std::vector<double>(6, 1.0)};
    for (int k = 0; k < 200; ++k)
    {
        const de::Point x = de::uniformPoint(box, rng);
        const de::Point o = de::betaOpposite(x, box, de::OppositionMode::Far, 10.0, 0.0, rng);
        int changed = 0;
        for (std::size_t j = 0; j < x.size(); ++j)
            changed += o[j] != x[j] ? 1 : 0;
        CHECK(changed == 1);
    }
}

TEST_CASE("betacode: diversity is 0 when collapsed and 1 for opposite corners", "[betacode]")
{
    const Bounds box{{0.0, -2.0}, {1.0, 2.0}};
    CHECK(de::populationDiversity({{0.5, 0.0}, {0.5, 0.0}, {0.5, 0.0}}, box) == 0.0);
    CHECK(de::populationDiversity({{0.0, -2.0}, {1.0, 2.0}}, box) == Approx(1.0));
    Rng rng(1);
    std::vector<de::Point> uniform;
    for (int k = 0; k < 60; ++k)
        uniform.push_back(de::uniformPoint(box, rng));
    const double d = de::populationDiversity(uniform, box);
    CHECK(d > 0.3); // a uniform population: RMS distance about sqrt(1/6) = 0.41
    CHECK(d < 0.45);
}

TEST_CASE("betacode: the jump uses far opposites while diverse and near ones once converged", "[betacode]")
{
    // Every trial after the initial population fails, so the jump after generation 1 works on the
    // initial points; dimensionRate = 0 changes one coordinate, kappa = 1e4 puts it at the mode.
    const std::size_t np = 10;
    const test::ScriptedProblem problem(3, -1.0, 1.0, test::initialThenInfinite({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    for (const char *threshold : {"0", "1"})
    {
        const bool far = std::string(threshold) == "0"; // diversity >= 0 always; >= 1 never here
        const auto points = test::evaluatedPoints(
            std::string("betacode:Jr=1,dimensionRate=0,kappa=10000,threshold=") + threshold, problem, 3 * np);
        REQUIRE(points.size() == 3 * np);
        const std::vector<de::Point> initial(points.begin(), points.begin() + np);
        const de::Interval range = de::extent(initial);
        for (std::size_t i = 0; i < np; ++i)
        {
            const auto &o = points[2 * np + i];
            std::size_t changed = 0;
            for (std::size_t j = 0; j < o.size(); ++j)
            {
                if (o[j] == initial[i][j])
                    continue;
                ++changed;
                const double width = range.upper[j] - range.lower[j];
                const double y = (initial[i][j] - range.lower[j]) / width;
                const double mode = far ? 1.0 - y : 0.5 * (y + 0.5);
                INFO("threshold " << threshold << ", member " << i << ", coordinate " << j);
                CHECK((o[j] - range.lower[j]) / width == Approx(mode).margin(0.05)); // sd <= 0.005
            }
            CHECK(changed == 1);
        }
    }
}

TEST_CASE("betacode: same seed, same run, converges on a shifted sphere", "[betacode]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5, 1.3);
    CHECK(test::sameRunTwice("betacode", problem, 1000, 5));
    CHECK(test::bestCost("betacode", problem, 5000, 5) < 1e-2);
}
