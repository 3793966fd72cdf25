#pragma once
// Building blocks shared by the differential-evolution family (RADES and its baselines): the
// population, index draws, linear-ranking selection, binomial crossover, bound repair and greedy
// selection. Small free functions so each mechanism can be tested on its own.

#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Params.h"
#include "junction/framework/Rng.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace junction::optimizers::de
{
    using Point = std::vector<double>;

    /** Individuals and their costs; x[i] has cost f[i]. */
    struct Population
    {
        std::vector<Point> x;
        std::vector<double> f;

        std::size_t size() const
        {
            return x.size();
        }
        /** Index of the lowest cost (the first one on ties). */
        std::size_t best() const;
    };

    // ---- parameters shared by the family ------------------------------------------------------

    /** Greedy one-to-one replacement rule. */
    enum class Acceptance
    {
        Better,       ///< replace when f(u) < f(x) (the RADES paper, Eq. 6; RobustOptimizer)
        BetterOrEqual ///< replace when f(u) <= f(x) (Storn-Price, pagmo): drifts on plateaus
    };

    /** What to do with a trial coordinate outside [lower, upper]. */
    enum class BoundRepair
    {
        Midpoint, ///< halfway between the violated bound and the reference vector (RobustOptimizer)
        Clip,     ///< onto the violated bound
        Resample  ///< uniform in [lower, upper] (pagmo's force_bounds_random)
    };

    /** Help lines of F and CR where an algorithm gives them another meaning. */
    struct SettingsHelp
    {
        std::string f = "scale factor F of the difference vector"; ///< empty: F is not declared
        std::string cr = "crossover probability CR (binomial)";
    };

    /** The parameters the whole family shares, read once by each constructor. */
    struct Settings
    {
        /** Declares NP (default 10, at least npMinimum because `why`), F (0.7) and CR (0.5), the
            paper's comparison settings, then `accept` (better|better-or-equal, default better) and
            `repair` (midpoint|clip|resample, default midpoint). */
        static void declare(ParamSet &params, std::int64_t npMinimum, const std::string &why,
                            const SettingsHelp &help = {});
        explicit Settings(const ParamSet &params);

        std::size_t np;
        double f; ///< 0 where F is not declared (DCMAEA draws F per target)
        double cr;
        Acceptance acceptance;
        BoundRepair repair;
    };

    // ---- problem and population ---------------------------------------------------------------

    /** Throws std::invalid_argument naming `owner` unless the problem has dimension >= 1 and a
        finite box with lower <= upper (DE samples its initial population uniformly in it). */
    void requireFiniteBox(const ObservedProblem &problem, const std::string &owner);

    /** A point drawn uniformly in the box. */
    Point uniformPoint(const Bounds &bounds, Rng &rng);

    /** Evaluates the points in order. Throws BudgetExhausted when the budget ends part way; the
        caller's state is then left as it was, because nothing is written before all costs exist. */
    std::vector<double> evaluateAll(ObservedProblem &problem, const std::vector<Point> &points);

    /** np uniform points, evaluated. */
    Population randomPopulation(ObservedProblem &problem, Rng &rng, std::size_t np);

    /** The permutation that sorts f ascending; stable, so equal costs keep their order. */
    std::vector<std::size_t> ascendingOrder(std::span<const double> f);

    template <class T> void permute(std::vector<T> &items, const std::vector<std::size_t> &order)
    {
        std::vector<T> out;
        out.reserve(order.size());
        for (std::size_t k : order)
            out.push_back(std::move(items[k]));
        items = std::move(out);
    }

    /** Sorts the population by cost (best first) and returns the permutation applied, so the
        caller can carry per-individual state (stagnation counters, z vectors) along. */
    std::vector<std::size_t> sortByCost(Population &pop);

    /** Keeps the np best of pop and extra together (truncation selection on the union, sorted). */
    void keepBest(Population &pop, Population extra, std::size_t np);

    /** Euclidean distance after scaling every dimension of the box to [0, 1] (a zero-width
        dimension contributes nothing). */
    double normalisedDistance(std::span<const double> a, std::span<const double> b, const Bounds &bounds);

    // ---- index draws --------------------------------------------------------------------------

    /** Draws k indices with `draw()` that differ from each other and from every index in
        `excluded`, by rejection. The caller guarantees that enough distinct indices are reachable. */
    template <std::size_t k, class Draw>
    std::array<std::size_t, k> drawDistinct(Draw &&draw, std::initializer_list<std::size_t> excluded)
    {
        std::array<std::size_t, k> out{};
        for (std::size_t n = 0; n < k; ++n)
        {
            for (;;)
            {
                const std::size_t r = draw();
                bool clash = false;
                for (std::size_t e : excluded)
                    clash = clash || r == e;
                for (std::size_t m = 0; m < n; ++m)
                    clash = clash || r == out[m];
                if (!clash)
                {
                    out[n] = r;
                    break;
                }
            }
        }
        return out;
    }

    // ---- linear-ranking selection -------------------------------------------------------------

    /** How a uniform number becomes a rank. */
    enum class RankFormula
    {
        /** floor(n / (2(beta-1)) * (beta - sqrt(beta^2 - 4(beta-1)u))): the exact inverse CDF of
            linear ranking with density proportional to beta - 2(beta-1)x on the sorted
            population (Sutton et al. 2007; RobustOptimizer's rbdebin.m). */
        Linear,
        /** The same with denominator (2 beta - 1), as the RADES paper prints Eq. 10. At beta = 2
            it reaches only the top two thirds of the population. */
        Printed
    };

    /** `beta` (default 2, the paper's setting) and `rank` (linear|printed, default linear). */
    void declareRanking(ParamSet &params);
    RankFormula rankFormula(const ParamSet &params);

    /** Samples 0-based ranks of a population of n sorted best first. */
    class RankSampler
    {
    public:
        /** Throws ParamError naming owner when beta <= 1 (the formula divides by beta - 1). */
        RankSampler(std::size_t n, double beta, RankFormula formula, const std::string &owner = "rank selection");

        std::size_t operator()(Rng &rng) const
        {
            return rank(rng.uniform());
        }
        /** The rank for a uniform number u in [0, 1). */
        std::size_t rank(double u) const;
        /** Exact probability of every rank 0..n-1. */
        std::vector<double> probabilities() const;
        /** How many ranks have a positive probability (fewer than n when beta > 2 or for Printed). */
        std::size_t reachable() const;

    private:
        std::size_t n_;
        double beta_;
        std::size_t reachable_ = 0;
        double scale_; // x = rank / n follows the linear-ranking law on [0, xmax_]; rank = floor(n x / scale_)
        double xmax_;
    };

    /** The sampler over the population given by NP, beta and rank in params, checked to reach at
        least `distinct` ranks, the number of distinct indices the draw needs (`who`, e.g. "r1, r2
        and the target"); throws ParamError naming the optimizer otherwise. */
    RankSampler populationRanks(const ParamSet &params, std::size_t distinct, const std::string &who);

    // ---- variation and selection --------------------------------------------------------------

    /** base + F (a - b). */
    Point differenceMutant(std::span<const double> base, std::span<const double> a, std::span<const double> b,
                           double F);

    /** Binomial crossover in place: keeps mutant[j] where U_j < CR or j = jrand, else takes
        reference[j]. jrand is drawn first, then one U_j per coordinate. */
    void binomialCrossover(Point &mutant, std::span<const double> reference, double cr, Rng &rng);

    /** Repairs every coordinate outside the box in place (a NaN coordinate takes the
        reference's value). reference must lie inside the box. */
    void repairBounds(Point &u, std::span<const double> reference, const Bounds &bounds, BoundRepair repair, Rng &rng);

    /** binomialCrossover then repairBounds: the trial vector, ready to evaluate. */
    Point makeTrial(Point mutant, std::span<const double> reference, double cr, const Bounds &bounds,
                    BoundRepair repair, Rng &rng);

    /** The DE/rand/1/bin trial of target i: donors r1, r2, r3 uniform, distinct and != i. */
    Point randOneBinTrial(const Population &pop, std::size_t i, const Settings &settings, const Bounds &bounds,
                          Rng &rng);

    enum class Outcome
    {
        Improved, ///< f(u) < f(x): the trial replaced its parent
        Tied,     ///< f(u) = f(x): replaced only under BetterOrEqual; never counts as a success
        Rejected
    };

    /** One-to-one greedy selection of trials[i] against pop[i]; returns what happened to each. */
    std::vector<Outcome> selectGreedy(Population &pop, std::vector<Point> trials, std::span<const double> costs,
                                      Acceptance acceptance);

    /** Builds one trial per individual with makeTrial(i), evaluates them all, then selects greedily.
        A generation cut short by the budget throws before the population is touched. */
    template <class MakeTrial>
    std::vector<Outcome> evolveGeneration(ObservedProblem &problem, Population &pop, Acceptance acceptance,
                                          MakeTrial &&makeTrial)
    {
        std::vector<Point> trials;
        trials.reserve(pop.size());
        for (std::size_t i = 0; i < pop.size(); ++i)
            trials.push_back(makeTrial(i));
        const std::vector<double> costs = evaluateAll(problem, trials);
        return selectGreedy(pop, std::move(trials), costs, acceptance);
    }

    /** One synchronous DE/rand/1/bin generation. */
    std::vector<Outcome> randOneBinGeneration(ObservedProblem &problem, Population &pop, const Settings &settings,
                                              Rng &rng);
} // namespace junction::optimizers::de
