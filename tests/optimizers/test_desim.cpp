// DESIM: the similarity window slides from the farthest members to the nearest as the budget
// is spent.

#include "DeTestSupport.h"
#include "junction/optimizers/de/DeSim.h"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace junction;
using namespace junction::optimizers;

TEST_CASE("desim: members are ordered by normalised distance to the target", "[desim]")
{
    const Bounds box{{0.0, 0.0}, {1.0, 100.0}};
    // Normalised, member 1 is 0.5 away, member 2 is 0.1 away (10 / 100), member 3 0.3.
    const std::vector<de::Point> points = {{0.0, 0.0}, {0.5, 0.0}, {0.0, 10.0}, {0.3, 0.0}};
    CHECK(similarityOrder(points, 0, box) == std::vector<std::size_t>{2, 3, 1});
}

TEST_CASE("desim: the window starts at the far end and ends at the near end", "[desim]")
{
    const std::size_t candidates = 9, width = 4;
    CHECK(similarityWindowStart(0.0, candidates, width) == 5); // positions 5..8: the farthest
    CHECK(similarityWindowStart(1.0, candidates, width) == 0); // positions 0..3: the nearest
    std::size_t previous = candidates;
    for (int k = 0; k <= 100; ++k)
    {
        const std::size_t start = similarityWindowStart(k / 100.0, candidates, width);
        CHECK(start <= previous);
        CHECK(start + width <= candidates);
        previous = start;
    }
}

TEST_CASE("desim: early trials draw far donors and late trials near ones", "[desim]")
{
    // Every trial fails, so the population stays the initial one; F = 0 and CR = 1 make each
    // trial its base donor.
    const std::size_t np = 10, generations = 100;
    const test::ScriptedProblem problem(2, -1.0, 1.0, test::initialThenInfinite({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    const auto points = test::evaluatedPoints("desim:F=0,CR=1", problem, np * (1 + generations));
    REQUIRE(points.size() == np * (1 + generations));
    const std::vector<de::Point> initial(points.begin(), points.begin() + np);
    const std::size_t width = 5; // lround(0.5 * 9)
    for (std::size_t g : {std::size_t{1}, generations})
        for (std::size_t i = 0; i < np; ++i)
        {
            const auto order = similarityOrder(initial, i, problem.bounds());
            const auto donor = std::find_if(order.begin(), order.end(),
                                            [&](std::size_t k) { return initial[k] == points[g * np + i]; });
            const auto position = static_cast<std::size_t>(donor - order.begin());
            INFO("generation " << g << ", target " << i << ", donor position " << position);
            if (g == 1)
                CHECK(position >= 9 - width); // t = 10/1010: the window is the farthest five
            else
                CHECK(position < width); // t = 1000/1010: the nearest five
        }
}

TEST_CASE("desim: same seed, same run, converges on a shifted sphere", "[desim]")
{
    const test::ScriptedProblem problem = test::sphereProblem(5, 1.3);
    CHECK_THROWS_AS(test::optimizers().create("desim:NP=3"), ParamError);
    CHECK(test::sameRunTwice("desim", problem, 1000, 5));
    CHECK(test::bestCost("desim", problem, 5000, 5) < 1e-2);
}
