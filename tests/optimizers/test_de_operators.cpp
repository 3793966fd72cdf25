// The shared differential-evolution building blocks: crossover, repair, index draws, sorting.

#include "DeTestSupport.h"
#include "junction/optimizers/de/DeArchive.h"
#include "junction/optimizers/de/DeOperators.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace junction;
using namespace junction::optimizers;

namespace
{
    Bounds unitBox(std::size_t n)
    {
        return {std::vector<double>(n, 0.0), std::vector<double>(n, 1.0)};
    }
} // namespace

TEST_CASE("binomial crossover keeps the jrand coordinate and takes the rest by CR", "[de]")
{
    Rng rng(3);
    const de::Point reference(6, 0.0);
    for (int trial = 0; trial < 200; ++trial)
    {
        de::Point mutant(6, 1.0);
        de::binomialCrossover(mutant, reference, 0.0, rng);
        CHECK(std::count(mutant.begin(), mutant.end(), 1.0) == 1); // CR = 0: exactly jrand
    }
    de::Point all(6, 1.0);
    de::binomialCrossover(all, reference, 1.0, rng);
    CHECK(std::count(all.begin(), all.end(), 1.0) == 6);

    // CR = 0.5 in 6-D: jrand plus each of the 5 others with probability 1/2, so 3.5 on average.
    std::size_t fromMutant = 0;
    const int trials = 20000;
    for (int trial = 0; trial < trials; ++trial)
    {
        de::Point mutant(6, 1.0);
        de::binomialCrossover(mutant, reference, 0.5, rng);
        fromMutant += static_cast<std::size_t>(std::count(mutant.begin(), mutant.end(), 1.0));
    }
    // Standard deviation of the mean: sqrt(5 * 0.25 / 20000) = 0.0079; allow 5 of them.
    CHECK(static_cast<double>(fromMutant) / trials == Approx(3.5).margin(0.04));
}

TEST_CASE("bound repair brings every coordinate into the box", "[de]")
{
    const Bounds box = unitBox(3);
    const de::Point reference = {0.2, 0.6, 1.0};
    Rng rng(1);

    de::Point u = {-1.0, 0.5, 3.0};
    de::repairBounds(u, reference, box, de::BoundRepair::Midpoint, rng);
    CHECK(u == de::Point{0.1, 0.5, 1.0}); // (0 + 0.2)/2, untouched, (1 + 1)/2

    u = {-1.0, 0.5, 3.0};
    de::repairBounds(u, reference, box, de::BoundRepair::Clip, rng);
    CHECK(u == de::Point{0.0, 0.5, 1.0});

    for (int k = 0; k < 100; ++k)
    {
        u = {-1.0, 0.5, 3.0};
        de::repairBounds(u, reference, box, de::BoundRepair::Resample, rng);
        CHECK(box.contains(u));
        CHECK(u[1] == 0.5);
    }

    u = {std::nan(""), 0.5, 0.5};
    de::repairBounds(u, reference, box, de::BoundRepair::Midpoint, rng);
    CHECK(u[0] == 0.2); // a NaN coordinate takes the reference's value
}

TEST_CASE("drawDistinct returns distinct indices that avoid the excluded ones", "[de]")
{
    Rng rng(11);
    std::vector<std::size_t> seen(5, 0);
    for (int k = 0; k < 2000; ++k)
    {
        const auto picks = de::drawDistinct<3>([&] { return rng.index(5); }, {2});
        const std::set<std::size_t> unique(picks.begin(), picks.end());
        REQUIRE(unique.size() == 3);
        REQUIRE(unique.count(2) == 0);
        for (std::size_t p : picks)
            ++seen[p];
    }
    CHECK(seen[2] == 0);
    for (std::size_t k : {0, 1, 3, 4})
        CHECK(seen[k] > 0);
}

TEST_CASE("sorting is stable and carries a permutation, keepBest truncates the union", "[de]")
{
    de::Population pop{{{0.0}, {1.0}, {2.0}, {3.0}}, {3.0, 1.0, test::inf, 1.0}};
    const auto order = de::sortByCost(pop);
    CHECK(order == std::vector<std::size_t>{1, 3, 0, 2});
    CHECK(pop.f == std::vector<double>{1.0, 1.0, 3.0, test::inf});
    CHECK(pop.x[0] == de::Point{1.0});
    CHECK(pop.x[1] == de::Point{3.0});

    de::keepBest(pop, de::Population{{{9.0}, {8.0}}, {0.5, 7.0}}, 3);
    CHECK(pop.f == std::vector<double>{0.5, 1.0, 1.0});
    CHECK(pop.x[0] == de::Point{9.0});
}

TEST_CASE("greedy selection: strict by default, ties move the parent only under better-or-equal", "[de]")
{
    de::Population pop{{{0.0}, {1.0}, {2.0}}, {1.0, 1.0, 1.0}};
    const std::vector<de::Point> trials = {{10.0}, {11.0}, {12.0}};
    const std::vector<double> costs = {0.5, 1.0, 2.0};

    de::Population strict = pop;
    auto outcomes = de::selectGreedy(strict, trials, costs, de::Acceptance::Better);
    CHECK(outcomes == std::vector<de::Outcome>{de::Outcome::Improved, de::Outcome::Tied, de::Outcome::Rejected});
    CHECK(strict.x == std::vector<de::Point>{{10.0}, {1.0}, {2.0}});

    de::Population loose = pop;
    outcomes = de::selectGreedy(loose, trials, costs, de::Acceptance::BetterOrEqual);
    CHECK(outcomes[1] == de::Outcome::Tied);
    CHECK(loose.x == std::vector<de::Point>{{10.0}, {11.0}, {2.0}});

    // +inf against +inf is a tie, never an improvement.
    de::Population infinite{{{0.0}}, {test::inf}};
    outcomes = de::selectGreedy(infinite, {{1.0}}, std::vector<double>{test::inf}, de::Acceptance::Better);
    CHECK(outcomes[0] == de::Outcome::Tied);
}

TEST_CASE("a bounded archive overwrites in FIFO order or at random, keeping slots in place", "[de]")
{
    Rng rng(2);
    de::BoundedArchive fifo(3, de::ArchiveDeletion::Fifo);
    for (int k = 0; k < 5; ++k)
        fifo.insert({double(k)}, double(10 - k), rng);
    REQUIRE(fifo.size() == 3);
    CHECK(fifo[0] == de::Point{3.0}); // members 0 and 1 were the oldest
    CHECK(fifo[1] == de::Point{4.0});
    CHECK(fifo[2] == de::Point{2.0});
    CHECK(fifo.rankedSlots() == std::vector<std::size_t>{1, 0, 2}); // costs 6, 7, 8
    fifo.insert({5.0}, 0.0, rng);
    CHECK(fifo[2] == de::Point{5.0}); // the write pointer wraps around

    de::BoundedArchive random(3, de::ArchiveDeletion::Random);
    for (int k = 0; k < 50; ++k)
    {
        random.insert({double(k)}, 0.0, rng);
        bool newcomerKept = false;
        for (std::size_t s = 0; s < random.size(); ++s)
            newcomerKept = newcomerKept || random[s] == de::Point{double(k)};
        CHECK(newcomerKept);
        CHECK(random.size() == std::min<std::size_t>(k + 1, 3));
    }
}

TEST_CASE("the problem must have a finite box of dimension at least one", "[de]")
{
    const test::ScriptedProblem empty(0, 0.0, 1.0, test::initialThenInfinite({}));
    ObservedProblem observed(empty, 10);
    CHECK_THROWS_AS(de::requireFiniteBox(observed, "x"), std::invalid_argument);
    const test::ScriptedProblem open(2, 0.0, test::inf, test::initialThenInfinite({}));
    ObservedProblem observedOpen(open, 10);
    CHECK_THROWS_WITH(de::requireFiniteBox(observedOpen, "x"), Catch::Contains("finite interval"));
}

TEST_CASE("every DE-family optimizer rejects a zero-dimensional or unbounded problem by name", "[de]")
{
    const test::ScriptedProblem empty(0, 0.0, 1.0, test::initialThenInfinite({}));
    const test::ScriptedProblem open(2, -test::inf, 1.0, test::initialThenInfinite({}));
    for (const char *name : {"rades", "derand", "rbde", "desps", "betacode", "desim", "dcmaea", "obde", "ums-shade"})
    {
        INFO(name);
        const auto optimizer = test::optimizers().create(name);
        for (const Problem *problem : {static_cast<const Problem *>(&empty), static_cast<const Problem *>(&open)})
        {
            ObservedProblem observed(*problem, 100);
            Rng rng(1);
            CHECK_THROWS_WITH(optimizer->minimize(observed, rng), Catch::StartsWith(std::string(name) + ": "));
            CHECK(observed.evaluations() == 0);
        }
    }
}
