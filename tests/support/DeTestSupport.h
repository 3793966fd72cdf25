#pragma once
// Helpers for the differential-evolution family's mechanism tests: a problem that records every
// point and answers with scripted costs, and runs of a registered optimizer on it.

#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"

#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace junction::test
{
    using Point = std::vector<double>;
    /** Cost of the k-th evaluation (0-based) at x. */
    using Script = std::function<double(std::size_t k, std::span<const double> x)>;

    inline constexpr double inf = std::numeric_limits<double>::infinity();

    class ScriptedProblem : public Problem
    {
    public:
        ScriptedProblem(std::size_t dim, double lower, double upper, Script script)
          : bounds_{std::vector<double>(dim, lower), std::vector<double>(dim, upper)}
          , script_(std::move(script))
        {
        }
        std::string name() const override
        {
            return "scripted";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            Evaluation e;
            e.cost = script_(points.size(), x);
            points.emplace_back(x.begin(), x.end());
            return e;
        }
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::None;
        }

        mutable std::vector<Point> points;

    private:
        Bounds bounds_;
        Script script_;
    };

    /** Costs `initial[k]` for the first evaluations, then +inf: no trial ever succeeds after that. */
    inline Script initialThenInfinite(std::vector<double> initial)
    {
        return [initial = std::move(initial)](std::size_t k, std::span<const double>)
        { return k < initial.size() ? initial[k] : inf; };
    }

    inline double sphere(std::span<const double> x)
    {
        double s = 0.0;
        for (double v : x)
            s += v * v;
        return s;
    }

    /** sum_j (x_j - centre)^2 on [-5, 5]^dim. */
    inline ScriptedProblem sphereProblem(std::size_t dim, double centre = 0.0)
    {
        return ScriptedProblem(dim, -5.0, 5.0,
                               [centre](std::size_t, std::span<const double> x)
                               {
                                   double s = 0.0;
                                   for (double v : x)
                                       s += (v - centre) * (v - centre);
                                   return s;
                               });
    }

    /** The sphere on [-5, 5]^dim, +inf where x_0 < 0. */
    inline ScriptedProblem halfInfiniteSphere(std::size_t dim)
    {
        return ScriptedProblem(dim, -5.0, 5.0,
                               [](std::size_t, std::span<const double> x) { return x[0] < 0.0 ? inf : sphere(x); });
    }

#ifdef JUNCTION_TEST_OPTIMIZERS
    /** A binary that runs the suites on other optimizers defines this (tests/python). */
    void JUNCTION_TEST_OPTIMIZERS(Registry<Optimizer> &registry);
#endif

    inline const Registry<Optimizer> &optimizers()
    {
        static const Registry<Optimizer> registry = []
        {
            Registry<Optimizer> r("optimizer");
#ifdef JUNCTION_TEST_OPTIMIZERS
            JUNCTION_TEST_OPTIMIZERS(r);
#else
            registerBuiltinOptimizers(r);
#endif
            return r;
        }();
        return registry;
    }

    /** Runs the optimizer made from spec on problem and returns every point it evaluated. */
    inline std::vector<Point> evaluatedPoints(const std::string &spec, const ScriptedProblem &problem,
                                              std::size_t budget, std::uint64_t seed = 1)
    {
        problem.points.clear();
        ObservedProblem observed(problem, budget);
        Rng rng(seed);
        optimizers().create(spec)->minimize(observed, rng);
        return problem.points;
    }

    /** True when two runs with the same seed evaluate the same points. */
    inline bool sameRunTwice(const std::string &spec, const ScriptedProblem &problem, std::size_t budget,
                             std::uint64_t seed)
    {
        return evaluatedPoints(spec, problem, budget, seed) == evaluatedPoints(spec, problem, budget, seed);
    }

    /** Best cost of the optimizer on the observed problem. */
    inline double bestCost(const std::string &spec, const Problem &problem, std::size_t budget, std::uint64_t seed)
    {
        ObservedProblem observed(problem, budget);
        Rng rng(seed);
        return optimizers().create(spec)->minimize(observed, rng).cost;
    }

    /** Pearson's chi-square statistic of observed counts against expected probabilities (cells
        with probability 0 must have count 0 and are skipped). */
    inline double chiSquare(const std::vector<std::size_t> &counts, const std::vector<double> &probabilities)
    {
        std::size_t n = 0;
        for (std::size_t c : counts)
            n += c;
        double chi = 0.0;
        for (std::size_t k = 0; k < counts.size(); ++k)
        {
            if (probabilities[k] == 0.0)
            {
                if (counts[k] != 0)
                    return inf;
                continue;
            }
            const double expected = probabilities[k] * static_cast<double>(n);
            const double d = static_cast<double>(counts[k]) - expected;
            chi += d * d / expected;
        }
        return chi;
    }

    /** Index of x among points, or points.size() when absent. */
    inline std::size_t indexOf(const std::vector<Point> &points, const Point &x)
    {
        for (std::size_t k = 0; k < points.size(); ++k)
            if (points[k] == x)
                return k;
        return points.size();
    }

    /** For an optimizer whose spec makes every trial equal to its base vector (F = 0, CR = 1):
        after NP initial points with the given costs, every trial fails, and counts[i][k] is how
        often target i (position in the generation) took initial point k as its base. */
    inline std::vector<std::vector<std::size_t>> baseCounts(const std::string &spec, std::vector<double> initialCosts,
                                                            std::size_t generations)
    {
        const std::size_t np = initialCosts.size();
        const ScriptedProblem problem(3, -1.0, 1.0, initialThenInfinite(std::move(initialCosts)));
        const auto points = evaluatedPoints(spec, problem, np * (1 + generations));
        std::vector<Point> initial;
        for (std::size_t k = 0; k < np && k < points.size(); ++k)
            initial.push_back(points[k]);
        std::vector<std::vector<std::size_t>> counts(np);
        for (auto &row : counts)
            row.resize(initial.size() + 1, 0);
        for (std::size_t k = np; k < points.size(); ++k)
            ++counts[k % np][indexOf(initial, points[k])];
        return counts;
    }

    /** True when u takes every coordinate from reference except at most one, which comes from mutant
        (binomial crossover with CR = 0 keeps exactly the jrand coordinate of the mutant). */
    inline bool referenceExceptOne(const Point &u, const Point &reference, const Point &mutant)
    {
        std::size_t fromMutant = 0;
        for (std::size_t j = 0; j < u.size(); ++j)
        {
            if (u[j] == reference[j])
                continue;
            if (u[j] != mutant[j])
                return false;
            ++fromMutant;
        }
        return fromMutant <= 1;
    }
} // namespace junction::test
