#include "junction/framework/Rng.h"

#include <catch2/catch.hpp>
#include <set>

using namespace junction;

TEST_CASE("same seed gives the same stream, different seeds differ", "[rng]")
{
    Rng a(42), b(42), c(43);
    for (int k = 0; k < 100; ++k)
    {
        const double x = a.uniform();
        CHECK(x == b.uniform());
        CHECK(x >= 0.0);
        CHECK(x < 1.0);
    }
    Rng d(42);
    CHECK(d.uniform() != c.uniform());
}

TEST_CASE("index is unbiased and in range", "[rng]")
{
    Rng rng(1);
    std::vector<int> counts(7, 0);
    const int n = 70000;
    for (int k = 0; k < n; ++k)
        ++counts[rng.index(7)];
    double chi2 = 0.0;
    for (int c : counts)
        chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
    CHECK(chi2 < 22.46); // chi-square(6) at p = 0.001
}

TEST_CASE("normal draws have the right mean and variance", "[rng]")
{
    Rng rng(3);
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < n; ++k)
    {
        const double z = rng.normal(2.0, 3.0);
        sum += z;
        sum2 += z * z;
    }
    const double mean = sum / n;
    CHECK(mean == Approx(2.0).margin(0.03)); // 4.5 standard errors
    CHECK(sum2 / n - mean * mean == Approx(9.0).margin(0.15));
}

TEST_CASE("derived seeds depend on the whole path, not on call order", "[rng]")
{
    const auto s1 = deriveSeed(1, {hashName("paper-1"), hashName("rades"), 0});
    CHECK(s1 == deriveSeed(1, {hashName("paper-1"), hashName("rades"), 0}));
    std::set<std::uint64_t> seeds;
    for (std::uint64_t run = 0; run < 1000; ++run)
        seeds.insert(deriveSeed(1, {hashName("paper-1"), hashName("rades"), run}));
    CHECK(seeds.size() == 1000);
    CHECK(deriveSeed(1, {1, 2}) != deriveSeed(1, {2, 1}));
    CHECK(deriveSeed(2, {1, 2}) != deriveSeed(1, {1, 2}));
    CHECK(hashName("rades") != hashName("rbde"));
}
