#include "junction/framework/study/Statistics.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace junction::stats
{
    namespace
    {
        void requireNoNaN(std::span<const double> values, const char *what)
        {
            for (double v : values)
                if (std::isnan(v))
                    throw std::invalid_argument(std::string(what) + ": NaN in the sample");
        }

        std::vector<std::size_t> sortedOrder(std::span<const double> values)
        {
            std::vector<std::size_t> order(values.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
            return order;
        }

        /** Two-sided p-value of a standard normal statistic. */
        double normalTwoSided(double z)
        {
            const boost::math::normal standard;
            return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, std::fabs(z))));
        }

        double sign(double v)
        {
            return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
        }

        /** (value - mean - 1/2 sgn(value - mean)) / sd, the continuity-corrected z; 0 when sd is 0. */
        double correctedZ(double value, double mean, double variance)
        {
            if (!(variance > 0.0))
                return 0.0;
            const double diff = value - mean;
            const double corrected = std::fabs(diff) <= 0.5 ? 0.0 : diff - 0.5 * sign(diff);
            return corrected / std::sqrt(variance);
        }

        /** Sum of probabilities of the integer values <= u in a distribution over 0..size-1. */
        double cdfUpTo(const std::vector<double> &pmf, double u)
        {
            if (u < 0.0)
                return 0.0;
            const auto last = static_cast<std::size_t>(std::floor(u + 1e-9));
            double sum = 0.0;
            for (std::size_t k = 0; k <= last && k < pmf.size(); ++k)
                sum += pmf[k];
            return std::min(1.0, sum);
        }
    } // namespace

    std::vector<double> midRanks(std::span<const double> values)
    {
        requireNoNaN(values, "midRanks");
        const auto order = sortedOrder(values);
        std::vector<double> ranks(values.size());
        for (std::size_t i = 0; i < order.size();)
        {
            std::size_t j = i;
            while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]])
                ++j;
            const double rank = 0.5 * static_cast<double>(i + j) + 1.0; // mean of ranks i+1 .. j+1
            for (std::size_t k = i; k <= j; ++k)
                ranks[order[k]] = rank;
            i = j + 1;
        }
        return ranks;
    }

    double tieTerm(std::span<const double> values)
    {
        std::vector<double> sorted(values.begin(), values.end());
        std::sort(sorted.begin(), sorted.end());
        double term = 0.0;
        for (std::size_t i = 0; i < sorted.size();)
        {
            std::size_t j = i;
            while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i])
                ++j;
            const double t = static_cast<double>(j - i + 1);
            term += t * t * t - t;
            i = j + 1;
        }
        return term;
    }

    double quantile(std::span<const double> values, double q)
    {
        if (values.empty())
            throw std::invalid_argument("quantile of an empty sample");
        if (!(q >= 0.0 && q <= 1.0))
            throw std::invalid_argument("quantile: q must be in [0, 1]");
        requireNoNaN(values, "quantile");
        std::vector<double> sorted(values.begin(), values.end());
        std::sort(sorted.begin(), sorted.end());
        const double h = q * static_cast<double>(sorted.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(h));
        const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
        if (h == static_cast<double>(lo) || sorted[lo] == sorted[hi])
            return sorted[lo]; // also avoids inf - inf
        return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
    }

    double median(std::span<const double> values)
    {
        return quantile(values, 0.5);
    }

    double rankSumExactCdf(std::size_t n1, std::size_t n2, double u)
    {
        // P_{m,n}(u) = m/(m+n) P_{m-1,n}(u-n) + n/(m+n) P_{m,n-1}(u): the largest pooled value is an
        // x (beating all n values of y) with probability m/(m+n). Probabilities stay in [0, 1], so
        // the recursion is stable where counting C(m+n, m) arrangements would overflow.
        std::vector<std::vector<double>> previous(n2 + 1, std::vector<double>{1.0}); // m = 0
        for (std::size_t m = 1; m <= n1; ++m)
        {
            std::vector<std::vector<double>> current(n2 + 1);
            current[0] = {1.0};
            for (std::size_t n = 1; n <= n2; ++n)
            {
                std::vector<double> pmf(m * n + 1, 0.0);
                const double px = double(m) / double(m + n);
                const auto &withX = previous[n]; // sizes (m-1, n), shifted by n
                for (std::size_t k = 0; k < withX.size(); ++k)
                    pmf[k + n] += px * withX[k];
                const auto &withY = current[n - 1]; // sizes (m, n-1)
                for (std::size_t k = 0; k < withY.size(); ++k)
                    pmf[k] += (1.0 - px) * withY[k];
                current[n] = std::move(pmf);
            }
            previous = std::move(current);
        }
        return cdfUpTo(previous[n2], u);
    }

    RankSumResult rankSumTest(std::span<const double> x, std::span<const double> y, PValueMethod method)
    {
        if (x.empty() || y.empty())
            throw std::invalid_argument("rank-sum test: both samples must be non-empty");
        std::vector<double> pooled(x.begin(), x.end());
        pooled.insert(pooled.end(), y.begin(), y.end());
        const std::vector<double> ranks = midRanks(pooled);
        const double n1 = double(x.size()), n2 = double(y.size()), n = n1 + n2;

        RankSumResult r;
        r.rankSum1 = std::accumulate(ranks.begin(), ranks.begin() + std::ptrdiff_t(x.size()), 0.0);
        r.u1 = r.rankSum1 - n1 * (n1 + 1.0) / 2.0;
        r.u2 = n1 * n2 - r.u1;
        const double mean = n1 * n2 / 2.0;
        r.direction = static_cast<int>(sign(r.u1 - mean));

        const double ties = tieTerm(pooled);
        const bool exactPossible = ties == 0.0;
        const bool exact = method == PValueMethod::Exact ||
                           (method == PValueMethod::Auto && exactPossible && x.size() * y.size() <= 2500);
        if (exact)
        {
            if (!exactPossible)
                throw std::invalid_argument("rank-sum test: the exact p-value needs samples without ties");
            r.exact = true;
            r.pValue = std::min(1.0, 2.0 * rankSumExactCdf(x.size(), y.size(), std::min(r.u1, r.u2)));
            return r;
        }
        const double variance = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
        r.z = correctedZ(r.u1, mean, variance);
        r.pValue = normalTwoSided(r.z);
        return r;
    }

    double signedRankExactCdf(std::size_t n, double w)
    {
        // Under H0 each rank k = 1..n enters W+ with probability 1/2 independently.
        std::vector<double> pmf{1.0};
        for (std::size_t k = 1; k <= n; ++k)
        {
            std::vector<double> next(pmf.size() + k, 0.0);
            for (std::size_t s = 0; s < pmf.size(); ++s)
            {
                next[s] += 0.5 * pmf[s];
                next[s + k] += 0.5 * pmf[s];
            }
            pmf = std::move(next);
        }
        return cdfUpTo(pmf, w);
    }

    SignedRankResult signedRankTest(std::span<const double> x, std::span<const double> y, PValueMethod method)
    {
        if (x.size() != y.size())
            throw std::invalid_argument("signed-rank test: paired samples must have the same size");
        requireNoNaN(x, "signed-rank test");
        requireNoNaN(y, "signed-rank test");
        std::vector<double> diffs;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i] != y[i])
                diffs.push_back(x[i] - y[i]);
        SignedRankResult r;
        r.n = diffs.size();
        if (r.n == 0)
            return r; // no evidence either way: p = 1
        std::vector<double> magnitudes(diffs.size());
        std::transform(diffs.begin(), diffs.end(), magnitudes.begin(), [](double d) { return std::fabs(d); });
        const std::vector<double> ranks = midRanks(magnitudes);
        for (std::size_t i = 0; i < diffs.size(); ++i)
            (diffs[i] > 0.0 ? r.wPlus : r.wMinus) += ranks[i];

        const double ties = tieTerm(magnitudes);
        const bool exactPossible = ties == 0.0 && r.n == x.size();
        const bool exact =
            method == PValueMethod::Exact || (method == PValueMethod::Auto && exactPossible && r.n <= 50);
        if (exact)
        {
            if (!exactPossible)
                throw std::invalid_argument(
                    "signed-rank test: the exact p-value needs nonzero differences without tied magnitudes");
            r.exact = true;
            r.pValue = std::min(1.0, 2.0 * signedRankExactCdf(r.n, std::min(r.wPlus, r.wMinus)));
            return r;
        }
        const double n = double(r.n);
        const double mean = n * (n + 1.0) / 4.0;
        const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ties / 48.0;
        r.z = correctedZ(r.wPlus, mean, variance);
        r.pValue = normalTwoSided(r.z);
        return r;
    }

    std::vector<double> holmAdjust(std::span<const double> pValues)
    {
        const std::size_t m = pValues.size();
        const auto order = sortedOrder(pValues);
        std::vector<double> adjusted(m);
        double running = 0.0;
        for (std::size_t i = 0; i < m; ++i)
        {
            running = std::max(running, std::min(1.0, double(m - i) * pValues[order[i]]));
            adjusted[order[i]] = running;
        }
        return adjusted;
    }

    FriedmanResult friedmanTest(const std::vector<std::vector<double>> &table)
    {
        if (table.size() < 2 || table.front().size() < 2)
            throw std::invalid_argument("Friedman test: needs at least 2 blocks and 2 treatments");
        FriedmanResult r;
        r.blocks = table.size();
        r.treatments = table.front().size();
        const double N = double(r.blocks), k = double(r.treatments);
        r.meanRanks.assign(r.treatments, 0.0);
        double ties = 0.0;
        for (const auto &row : table)
        {
            if (row.size() != r.treatments)
                throw std::invalid_argument("Friedman test: every block needs one value per treatment");
            const auto ranks = midRanks(row);
            for (std::size_t j = 0; j < ranks.size(); ++j)
                r.meanRanks[j] += ranks[j] / N;
            ties += tieTerm(row);
        }
        double sumSquares = 0.0;
        for (double rank : r.meanRanks)
            sumSquares += rank * rank;
        const double uncorrected = 12.0 * N / (k * (k + 1.0)) * (sumSquares - k * (k + 1.0) * (k + 1.0) / 4.0);
        const double correction = 1.0 - ties / (N * k * (k * k - 1.0));
        r.chiSquare = correction > 0.0 ? std::max(0.0, uncorrected / correction) : 0.0;
        r.pValue = boost::math::cdf(boost::math::complement(boost::math::chi_squared(k - 1.0), r.chiSquare));

        const double denominator = N * (k - 1.0) - r.chiSquare;
        if (denominator > 0.0)
        {
            r.imanDavenportF = (N - 1.0) * r.chiSquare / denominator;
            r.imanDavenportP = boost::math::cdf(
                boost::math::complement(boost::math::fisher_f(k - 1.0, (k - 1.0) * (N - 1.0)), r.imanDavenportF));
        }
        else
        {
            r.imanDavenportF = std::numeric_limits<double>::infinity(); // complete agreement of all blocks
            r.imanDavenportP = 0.0;
        }
        return r;
    }

    std::vector<PostHocComparison> friedmanPostHoc(const FriedmanResult &friedman, std::size_t control)
    {
        if (control >= friedman.treatments)
            throw std::invalid_argument("Friedman post-hoc: control index out of range");
        const double k = double(friedman.treatments), N = double(friedman.blocks);
        const double se = std::sqrt(k * (k + 1.0) / (6.0 * N));
        std::vector<PostHocComparison> out;
        std::vector<double> raw;
        for (std::size_t j = 0; j < friedman.treatments; ++j)
        {
            if (j == control)
                continue;
            PostHocComparison c;
            c.treatment = j;
            c.z = (friedman.meanRanks[j] - friedman.meanRanks[control]) / se;
            c.pValue = normalTwoSided(c.z);
            raw.push_back(c.pValue);
            out.push_back(c);
        }
        const auto adjusted = holmAdjust(raw);
        for (std::size_t i = 0; i < out.size(); ++i)
            out[i].holmP = adjusted[i];
        return out;
    }

    double varghaDelaneyA12(std::span<const double> x, std::span<const double> y)
    {
        if (x.empty() || y.empty())
            throw std::invalid_argument("A12: both samples must be non-empty");
        double wins = 0.0;
        for (double a : x)
            for (double b : y)
                wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
        return wins / (double(x.size()) * double(y.size()));
    }

    Outcome compareMinimizing(std::span<const double> x, std::span<const double> y, double alpha)
    {
        const RankSumResult r = rankSumTest(x, y);
        if (!(r.pValue < alpha) || r.direction == 0)
            return Outcome::Equal;
        return r.direction < 0 ? Outcome::Better : Outcome::Worse;
    }
} // namespace junction::stats
