// Worked values: each case is derived by hand (or from a textbook table) in docs/statistics.md.
#include "junction/framework/Rng.h"
#include "junction/framework/study/Statistics.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace junction;
using namespace junction::stats;
using V = std::vector<double>;

TEST_CASE("mid-ranks average the ranks a tie group spans", "[statistics]")
{
    CHECK(midRanks(V{10, 30, 20}) == V{1, 3, 2});
    CHECK(midRanks(V{1, 2, 2, 3, 2, 3, 4, 5}) == V{1, 3, 3, 5.5, 3, 5.5, 7, 8});
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(midRanks(V{inf, 1, inf}) == V{2.5, 1, 2.5});
    CHECK(tieTerm(V{1, 2, 2, 2, 3, 3}) == 24 + 6);
    CHECK_THROWS_AS(midRanks(V{1, std::nan("")}), std::invalid_argument);
}

TEST_CASE("quantiles interpolate linearly (R type 7)", "[statistics]")
{
    CHECK(median(V{3, 1, 2}) == 2);
    CHECK(median(V{4, 1, 3, 2}) == 2.5);
    CHECK(quantile(V{1, 2, 3, 4, 5}, 0.25) == 2);
    CHECK(quantile(V{1, 2, 3, 4}, 0.25) == Approx(1.75));
    CHECK(quantile(V{1, 2, 3, 4}, 0.75) == Approx(3.25));
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(quantile(V{1, inf, inf}, 0.75) == inf);
    CHECK_THROWS_AS(quantile(V{}, 0.5), std::invalid_argument);
}

TEST_CASE("rank-sum exact p-values: hand-counted cases", "[statistics][ranksum]")
{
    // x = {1,2,4}, y = {3,5,6,7}: R1 = 7, U1 = 1; of the C(7,3) = 35 arrangements, U = 0 and U = 1
    // occur once each, so p = 2 * 2/35.
    const auto r = rankSumTest(V{1, 2, 4}, V{3, 5, 6, 7});
    CHECK(r.exact);
    CHECK(r.rankSum1 == 7);
    CHECK(r.u1 == 1);
    CHECK(r.u2 == 11);
    CHECK(r.direction == -1);
    CHECK(r.pValue == Approx(4.0 / 35.0).epsilon(1e-12));
    // Complete separation of 3 and 3: p = 2 / C(6,3) = 0.1, from either side.
    CHECK(rankSumTest(V{1, 2, 3}, V{4, 5, 6}).pValue == Approx(0.1).epsilon(1e-12));
    CHECK(rankSumTest(V{4, 5, 6}, V{1, 2, 3}).pValue == Approx(0.1).epsilon(1e-12));
    CHECK(rankSumTest(V{4, 5, 6}, V{1, 2, 3}).direction == 1);
    // The middle of the distribution: p is capped at 1.
    CHECK(rankSumTest(V{1, 4}, V{2, 3}).pValue == 1.0);
}

TEST_CASE("rank-sum exact distribution matches the textbook critical value for n1 = n2 = 10", "[statistics][ranksum]")
{
    // Tables of Mann-Whitney critical values give U = 23 for n1 = n2 = 10, two-sided alpha = 0.05:
    // P(U <= 23) <= 0.025 < P(U <= 24). The counts are 3996 and 4843 of C(20,10) = 184756.
    CHECK(rankSumExactCdf(10, 10, 23) == Approx(3996.0 / 184756.0).epsilon(1e-12));
    CHECK(rankSumExactCdf(10, 10, 24) == Approx(4843.0 / 184756.0).epsilon(1e-12));
    CHECK(rankSumExactCdf(10, 10, 100) == Approx(1.0));
    CHECK(rankSumExactCdf(4, 3, 12) == Approx(1.0));
    // Symmetry: P(U <= u) = P(U >= n1 n2 - u).
    CHECK(rankSumExactCdf(7, 5, 10) == Approx(1.0 - rankSumExactCdf(7, 5, 24)).epsilon(1e-12));
}

TEST_CASE("rank-sum normal approximation with ties and continuity correction", "[statistics][ranksum]")
{
    // x = {1,2,2,3}, y = {2,3,4,5}: R1 = 12.5, U1 = 2.5, mu = 8, tie groups of 3 and 2 (T = 30),
    // sigma^2 = 16/12 (9 - 30/56) = 11.2857..., z = (2.5 - 8 + 0.5) / sigma = -1.488351.
    const auto r = rankSumTest(V{1, 2, 2, 3}, V{2, 3, 4, 5});
    CHECK_FALSE(r.exact);
    CHECK(r.u1 == 2.5);
    CHECK(r.z == Approx(-1.4883513944689681).epsilon(1e-12));
    CHECK(r.pValue == Approx(0.13665824773814753).epsilon(1e-9));
    CHECK_THROWS_AS(rankSumTest(V{1, 2, 2, 3}, V{2, 3, 4, 5}, PValueMethod::Exact), std::invalid_argument);
    // All values equal: no evidence, p = 1.
    const auto same = rankSumTest(V{5, 5, 5}, V{5, 5});
    CHECK(same.pValue == 1.0);
    CHECK(same.direction == 0);
}

TEST_CASE("rank-sum exact and normal p-values agree for 20 vs 20 runs", "[statistics][ranksum]")
{
    Rng rng(7);
    for (int trial = 0; trial < 20; ++trial)
    {
        V x(20), y(20);
        for (auto &v : x)
            v = rng.uniform();
        for (auto &v : y)
            v = rng.uniform() + 0.02 * trial;
        const double exact = rankSumTest(x, y, PValueMethod::Exact).pValue;
        const double normal = rankSumTest(x, y, PValueMethod::Normal).pValue;
        CHECK(std::fabs(exact - normal) < 0.01);
    }
}

TEST_CASE("signed-rank exact p-values: hand-counted and textbook cases", "[statistics][signedrank]")
{
    // d = {1,-2,3,4,5}: W+ = 13, W- = 2; subsets of {1..5} with sum <= 2 are {}, {1}, {2}: p = 2 * 3/32.
    const auto r = signedRankTest(V{2, 1, 6, 8, 10}, V{1, 3, 3, 4, 5});
    CHECK(r.exact);
    CHECK(r.n == 5);
    CHECK(r.wPlus == 13);
    CHECK(r.wMinus == 2);
    CHECK(r.pValue == Approx(6.0 / 32.0).epsilon(1e-12));
    // Wilcoxon tables: n = 10, two-sided alpha = 0.05 gives T = 8 (25 and 33 of 1024 subsets).
    CHECK(signedRankExactCdf(10, 8) == Approx(25.0 / 1024.0).epsilon(1e-12));
    CHECK(signedRankExactCdf(10, 9) == Approx(33.0 / 1024.0).epsilon(1e-12));
    CHECK(signedRankExactCdf(10, 55) == Approx(1.0));
}

TEST_CASE("signed-rank normal approximation drops zeros and corrects for ties", "[statistics][signedrank]")
{
    // d = {0, 1, -1, 2, 2, 3, -4, 5}: n = 7 after dropping the zero; |d| mid-ranks
    // 1.5 1.5 3.5 3.5 5 6 7; W+ = 20.5, W- = 7.5; mu = 14; T = 6 + 6;
    // sigma^2 = 7*8*15/24 - 12/48 = 34.75; z = (20.5 - 14 - 0.5) / sqrt(34.75) = 1.017827.
    const V x{5, 6, 4, 7, 8, 9, 1, 10};
    const V y{5, 5, 5, 5, 6, 6, 5, 5};
    const auto r = signedRankTest(x, y);
    CHECK_FALSE(r.exact);
    CHECK(r.n == 7);
    CHECK(r.wPlus == 20.5);
    CHECK(r.wMinus == 7.5);
    CHECK(r.z == Approx(1.0178267156159653).epsilon(1e-12));
    CHECK(r.pValue == Approx(0.3087603135275325).epsilon(1e-9));
    CHECK(signedRankTest(V{1, 2}, V{1, 2}).pValue == 1.0);
    CHECK_THROWS_AS(signedRankTest(V{1, 2}, V{1}), std::invalid_argument);
}

TEST_CASE("Holm adjusts step-down and keeps the input order", "[statistics][holm]")
{
    // Sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 -> 0.02, 0.03, 0.06, 0.04 -> running max 0.06.
    const V adjusted = holmAdjust(V{0.01, 0.04, 0.03, 0.005});
    REQUIRE(adjusted.size() == 4);
    CHECK(adjusted[0] == Approx(0.03));
    CHECK(adjusted[1] == Approx(0.06));
    CHECK(adjusted[2] == Approx(0.06));
    CHECK(adjusted[3] == Approx(0.02));
    CHECK(holmAdjust(V{0.6, 0.9})[0] == 1.0); // capped at 1
}

TEST_CASE("Friedman test on a hand-ranked 4 x 3 table", "[statistics][friedman]")
{
    // Ranks per block: (1,2,3) (2,1,3) (1,3,2) (1,2,3); mean ranks 1.25, 2, 2.75;
    // chi2 = 12*4/(3*4) (13.125 - 12) = 4.5; with 2 df, p = exp(-4.5/2).
    // Iman-Davenport F = 3*4.5/(8 - 4.5) = 27/7 on (2, 6) df, p = (1 + 2F/6)^-3.
    const std::vector<V> table{{1, 2, 3}, {20, 10, 30}, {1, 3, 2}, {0.1, 0.2, 0.3}};
    const auto f = friedmanTest(table);
    CHECK(f.blocks == 4);
    CHECK(f.treatments == 3);
    CHECK(f.meanRanks == V{1.25, 2.0, 2.75});
    CHECK(f.chiSquare == Approx(4.5).epsilon(1e-12));
    CHECK(f.pValue == Approx(std::exp(-2.25)).epsilon(1e-10));
    CHECK(f.imanDavenportF == Approx(27.0 / 7.0).epsilon(1e-12));
    CHECK(f.imanDavenportP == Approx(std::pow(1.0 + 2.0 * (27.0 / 7.0) / 6.0, -3.0)).epsilon(1e-10));

    // Post-hoc against treatment 0: SE = sqrt(3*4/(6*4)); z = 0.75/SE and 1.5/SE.
    const auto post = friedmanPostHoc(f, 0);
    REQUIRE(post.size() == 2);
    CHECK(post[0].treatment == 1);
    CHECK(post[0].z == Approx(1.0606601717798212).epsilon(1e-12));
    CHECK(post[0].pValue == Approx(0.28884436634648497).epsilon(1e-9));
    CHECK(post[1].z == Approx(2.1213203435596424).epsilon(1e-12));
    CHECK(post[1].pValue == Approx(0.0338948535246893).epsilon(1e-9));
    CHECK(post[1].holmP == Approx(2 * 0.0338948535246893).epsilon(1e-9));
    CHECK(post[0].holmP == Approx(0.28884436634648497).epsilon(1e-9));
}

TEST_CASE("Friedman tie correction", "[statistics][friedman]")
{
    // Blocks (1,1,2) and (1,2,3): ranks (1.5,1.5,3) and (1,2,3); mean ranks 1.25, 1.75, 3;
    // uncorrected chi2 = 12*2/12 (1.5625 + 3.0625 + 9 - 12) = 3.25; T = 6, correction
    // 1 - 6/(2*3*8) = 0.875; chi2 = 3.25 / 0.875 = 26/7.
    const auto f = friedmanTest({{1, 1, 2}, {1, 2, 3}});
    CHECK(f.meanRanks == V{1.25, 1.75, 3.0});
    CHECK(f.chiSquare == Approx(26.0 / 7.0).epsilon(1e-12));
    CHECK(f.pValue == Approx(std::exp(-13.0 / 7.0)).epsilon(1e-10));
    const auto allTied = friedmanTest({{1, 1}, {2, 2}});
    CHECK(allTied.chiSquare == 0.0);
    CHECK(allTied.pValue == Approx(1.0));
    CHECK_THROWS_AS(friedmanTest({{1, 2}}), std::invalid_argument);
    CHECK_THROWS_AS(friedmanTest({{1, 2}, {1, 2, 3}}), std::invalid_argument);
}

TEST_CASE("Vargha-Delaney A12 and the +/=/- verdict", "[statistics]")
{
    // x = {1,2,3}, y = {2,4}: one pair with x > y (3 > 2) and one tie (2 = 2): (1 + 0.5) / 6.
    CHECK(varghaDelaneyA12(V{1, 2, 3}, V{2, 4}) == Approx(0.25));
    CHECK(varghaDelaneyA12(V{5, 6}, V{1, 2}) == 1.0);

    V low, high;
    for (int i = 0; i < 10; ++i)
    {
        low.push_back(i);
        high.push_back(i + 100);
    }
    CHECK(compareMinimizing(low, high) == Outcome::Better);
    CHECK(compareMinimizing(high, low) == Outcome::Worse);
    CHECK(compareMinimizing(low, low) == Outcome::Equal);
    // p = 0.1 for complete separation of 3 and 3: not significant at 5%.
    CHECK(compareMinimizing(V{1, 2, 3}, V{4, 5, 6}) == Outcome::Equal);
}
