// OBDE: static opposites at initialisation, dynamic opposites in generation jumps.

#include "DeTestSupport.h"
#include "junction/optimizers/de/Opposition.h"

#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("obde: opposites mirror a point in the box or in the population's extent", "[obde]")
{
    const de::Interval box{{-1.0, 0.0}, {3.0, 10.0}};
    CHECK(de::opposite(std::vector<double>{0.0, 2.5}, box) == de::Point{2.0, 7.5});
    const std::vector<de::Point> pop = {{0.0, 4.0}, {1.0, 6.0}, {0.5, 5.5}};
    const de::Interval dynamic = de::extent(pop);
    CHECK(dynamic.lower == de::Point{0.0, 4.0});
    CHECK(dynamic.upper == de::Point{1.0, 6.0});
    CHECK(de::opposite(pop[2], dynamic) == de::Point{0.5, 4.5});
}

TEST_CASE("obde: initialisation evaluates the static opposites of the first NP points", "[obde]")
{
    const std::size_t np = 10;
    const test::ScriptedProblem problem(3, -2.0, 5.0,
                                          [](std::size_t, std::span<const double> x) { return test::sphere(x); });
    const auto points = test::evaluatedPoints("obde", problem, 2 * np);
    REQUIRE(points.size() == 2 * np);
    for (std::size_t k = 0; k < np; ++k)
        CHECK(points[np + k] == de::opposite(points[k], problem.bounds()));
}

TEST_CASE("obde: a generation jump evaluates the dynamic opposites of the population", "[obde]")
{
    // Jr = 1: after the opposition initialisation (2 NP) and one generation (NP) come NP dynamic
    // opposites o_k = MIN + MAX - x_k. Their own extent equals the population's, so c = min o + max o
    // per dimension recovers MIN + MAX and every c - o_k must be an already evaluated point.
    const std::size_t np = 10;
    const test::ScriptedProblem problem(3, -2.0, 5.0,
                                          [](std::size_t, std::span<const double> x) { return test::sphere(x); });
    const auto points = test::evaluatedPoints("obde:Jr=1", problem, 4 * np);
    REQUIRE(points.size() == 4 * np);
    const std::vector<de::Point> jump(points.begin() + 3 * np, points.end());
    const de::Interval e = de::extent(jump);
    const std::vector<de::Point> earlier(points.begin(), points.begin() + 3 * np);
    for (const auto &o : jump)
    {
        de::Point x(o.size());
        for (std::size_t j = 0; j < o.size(); ++j)
            x[j] = e.lower[j] + e.upper[j] - o[j];
        bool found = false;
        for (const auto &p : earlier)
        {
            bool same = true;
            for (std::size_t j = 0; j < x.size(); ++j)
                same = same && std::abs(p[j] - x[j]) < 1e-12;
            found = found || same;
        }
        CHECK(found);
        CHECK(problem.bounds().contains(o));
    }
}

TEST_CASE("obde: same seed, same run, converges on a shifted sphere", "[obde]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5, 1.3);
    CHECK_THROWS_AS(test::optimizers().create("obde:NP=3"), ParamError);
    CHECK(test::sameRunTwice("obde", problem, 1000, 5));
    CHECK(test::bestCost("obde", problem, 5000, 5) < 1e-2);
}
