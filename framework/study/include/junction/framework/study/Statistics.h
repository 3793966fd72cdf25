#pragma once
// Nonparametric statistics for comparing stochastic optimizers (Derrac et al., Swarm Evol. Comput.
// 1(1):3-18, 2011): rank-sum and signed-rank tests, Friedman with Holm post-hoc, Vargha-Delaney A12.
// Worked values and formulas: docs/statistics.md. p-values come from Boost.Math distributions.

#include <cstddef>
#include <span>
#include <vector>

namespace junction::stats
{
    /** How a test computes its p-value. Auto: exact when the sample has no ties (and, for the
        signed-rank test, no zero differences) and is small enough (see each test), else Normal. */
    enum class PValueMethod
    {
        Auto,
        Exact,
        Normal
    };

    /** Ranks 1..n with ties given the mean of the ranks they span (mid-ranks). */
    std::vector<double> midRanks(std::span<const double> values);

    /** Sum over tie groups of t^3 - t, where t is the size of each group of equal values. */
    double tieTerm(std::span<const double> values);

    /** Linear-interpolation quantile (R type 7, NumPy's default) of q in [0, 1]; values need not be
        sorted. Throws std::invalid_argument on an empty sample. */
    double quantile(std::span<const double> values, double q);
    double median(std::span<const double> values);

    struct RankSumResult
    {
        double u1 = 0.0;       // Mann-Whitney U of x: number of pairs (x_i, y_j) with x_i > y_j, ties 1/2
        double u2 = 0.0;       // n1 n2 - u1
        double rankSum1 = 0.0; // sum of the mid-ranks of x in the pooled sample
        double z = 0.0;        // standardized U1 (continuity corrected); 0 when exact
        double pValue = 1.0;   // two-sided
        bool exact = false;
        /** Sign of the location shift by mean rank: -1 when x tends to be smaller than y. */
        int direction = 0;
    };

    /** Wilcoxon rank-sum (Mann-Whitney U) two-sided test of x against y. Auto is exact when the
        pooled sample has no ties and n1 * n2 <= 2500; the normal approximation uses the tie
        correction and a continuity correction of 1/2. Both samples must be non-empty. */
    RankSumResult rankSumTest(std::span<const double> x, std::span<const double> y,
                              PValueMethod method = PValueMethod::Auto);

    /** P(U <= u) for U of samples of sizes n1, n2 without ties (exact null distribution). */
    double rankSumExactCdf(std::size_t n1, std::size_t n2, double u);

    struct SignedRankResult
    {
        std::size_t n = 0;  // pairs with a nonzero difference
        double wPlus = 0.0; // sum of the mid-ranks of |d| over d = x - y > 0
        double wMinus = 0.0;
        double z = 0.0;      // continuity corrected; 0 when exact
        double pValue = 1.0; // two-sided
        bool exact = false;
    };

    /** Wilcoxon signed-rank two-sided test on paired samples x, y (same size). Zero differences
        are dropped (Wilcoxon's method). Auto is exact when there are no zero differences, no tied
        |d| and n <= 50; the normal approximation uses the tie correction and continuity 1/2. */
    SignedRankResult signedRankTest(std::span<const double> x, std::span<const double> y,
                                    PValueMethod method = PValueMethod::Auto);

    /** P(W+ <= w) for n nonzero differences without ties (exact null distribution). */
    double signedRankExactCdf(std::size_t n, double w);

    /** Holm step-down adjusted p-values, in the input order: reject H_i at level alpha when the
        adjusted p_i <= alpha. */
    std::vector<double> holmAdjust(std::span<const double> pValues);

    struct FriedmanResult
    {
        std::size_t blocks = 0;        // N (problems)
        std::size_t treatments = 0;    // k (algorithms)
        std::vector<double> meanRanks; // per treatment; rank 1 = smallest value in a block
        double chiSquare = 0.0;        // tie-corrected Friedman statistic
        double pValue = 1.0;           // chi-square with k - 1 degrees of freedom
        double imanDavenportF = 0.0;   // F with (k-1, (k-1)(N-1)) degrees of freedom
        double imanDavenportP = 1.0;
    };

    /** Friedman test; table[b][j] is the value of treatment j on block b (lower is better). Needs
        at least 2 blocks and 2 treatments, all rows of equal length. */
    FriedmanResult friedmanTest(const std::vector<std::vector<double>> &table);

    struct PostHocComparison
    {
        std::size_t treatment = 0;
        double z = 0.0;      // (R_j - R_control) / sqrt(k (k + 1) / (6 N))
        double pValue = 1.0; // unadjusted, two-sided
        double holmP = 1.0;  // Holm adjusted over the k - 1 comparisons
    };

    /** Each treatment against the control by the mean-rank z test (Demsar 2006), Holm adjusted;
        one entry per treatment other than the control, in treatment order. */
    std::vector<PostHocComparison> friedmanPostHoc(const FriedmanResult &friedman, std::size_t control);

    /** Vargha-Delaney A12 = P(X > Y) + P(X = Y) / 2. When minimising, 1 - A12 is the probability
        that a run of X beats a run of Y. */
    double varghaDelaneyA12(std::span<const double> x, std::span<const double> y);

    /** The +/=/- verdict of row sample against column sample when minimising. */
    enum class Outcome
    {
        Better,
        Equal,
        Worse
    };

    /** Better when the rank-sum test rejects at alpha and x has the lower mean rank, Worse when it
        rejects and x has the higher mean rank, Equal otherwise. */
    Outcome compareMinimizing(std::span<const double> x, std::span<const double> y, double alpha = 0.05);
} // namespace junction::stats
