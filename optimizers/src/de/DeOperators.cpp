#include "junction/optimizers/de/DeOperators.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace junction::optimizers::de
{
    std::size_t Population::best() const
    {
        return static_cast<std::size_t>(std::min_element(f.begin(), f.end()) - f.begin());
    }

    void Settings::declare(ParamSet &params, std::int64_t npMinimum, const std::string &why, const SettingsHelp &help)
    {
        params.declareInteger("NP", 10, npMinimum, 100000,
                              "population size; at least " + std::to_string(npMinimum) + " because " + why);
        if (!help.f.empty())
            params.declareReal("F", 0.7, 0.0, 2.0, help.f);
        params.declareReal("CR", 0.5, 0.0, 1.0, help.cr);
        params.declareChoice("accept", "better", {"better", "better-or-equal"},
                             "a trial replaces its parent when its cost is lower (better) or not higher; a tie is "
                             "never counted as a success");
        params.declareChoice("repair", "midpoint", {"midpoint", "clip", "resample"},
                             "bound repair of a trial coordinate outside the box: halfway to the reference "
                             "vector, onto the bound, or uniform in the box");
    }

    namespace
    {
        BoundRepair boundRepair(const std::string &name)
        {
            if (name == "clip")
                return BoundRepair::Clip;
            if (name == "resample")
                return BoundRepair::Resample;
            return BoundRepair::Midpoint;
        }
    } // namespace

    Settings::Settings(const ParamSet &params)
      : np(static_cast<std::size_t>(params.integer("NP")))
      , f(params.contains("F") ? params.real("F") : 0.0)
      , cr(params.real("CR"))
      , acceptance(params.choice("accept") == "better" ? Acceptance::Better : Acceptance::BetterOrEqual)
      , repair(boundRepair(params.choice("repair")))
    {
    }

    void requireFiniteBox(const ObservedProblem &problem, const std::string &owner)
    {
        const Bounds &b = problem.bounds();
        if (b.dimension() == 0)
            throw std::invalid_argument(owner + ": problem '" + problem.problem().name() +
                                        "' has dimension 0; differential evolution needs at least one variable");
        if (b.upper.size() != b.lower.size())
            throw std::invalid_argument(owner + ": problem '" + problem.problem().name() +
                                        "' has lower and upper bounds of different lengths");
        for (std::size_t j = 0; j < b.dimension(); ++j)
            if (!std::isfinite(b.lower[j]) || !std::isfinite(b.upper[j]) || b.lower[j] > b.upper[j])
            {
                std::ostringstream msg;
                msg << owner << ": problem '" << problem.problem().name() << "' has bounds [" << b.lower[j] << ", "
                    << b.upper[j] << "] in dimension " << j << "; a finite interval with lower <= upper is required";
                throw std::invalid_argument(msg.str());
            }
    }

    Point uniformPoint(const Bounds &bounds, Rng &rng)
    {
        Point x(bounds.dimension());
        for (std::size_t j = 0; j < x.size(); ++j)
            x[j] = std::min(rng.uniform(bounds.lower[j], bounds.upper[j]), bounds.upper[j]);
        return x;
    }

    std::vector<double> evaluateAll(ObservedProblem &problem, const std::vector<Point> &points)
    {
        std::vector<double> costs;
        costs.reserve(points.size());
        for (const Point &x : points)
            costs.push_back(problem.evaluate(x));
        return costs;
    }

    Population randomPopulation(ObservedProblem &problem, Rng &rng, std::size_t np)
    {
        Population pop;
        for (std::size_t i = 0; i < np; ++i)
            pop.x.push_back(uniformPoint(problem.bounds(), rng));
        pop.f = evaluateAll(problem, pop.x);
        return pop;
    }

    std::vector<std::size_t> ascendingOrder(std::span<const double> f)
    {
        std::vector<std::size_t> order(f.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
        return order;
    }

    std::vector<std::size_t> sortByCost(Population &pop)
    {
        const std::vector<std::size_t> order = ascendingOrder(pop.f);
        permute(pop.x, order);
        permute(pop.f, order);
        return order;
    }

    void keepBest(Population &pop, Population extra, std::size_t np)
    {
        for (std::size_t k = 0; k < extra.size(); ++k)
        {
            pop.x.push_back(std::move(extra.x[k]));
            pop.f.push_back(extra.f[k]);
        }
        sortByCost(pop);
        pop.x.resize(np);
        pop.f.resize(np);
    }

    double normalisedDistance(std::span<const double> a, std::span<const double> b, const Bounds &bounds)
    {
        double sum = 0.0;
        for (std::size_t j = 0; j < a.size(); ++j)
        {
            const double width = bounds.upper[j] - bounds.lower[j];
            if (width > 0.0)
            {
                const double d = (a[j] - b[j]) / width;
                sum += d * d;
            }
        }
        return std::sqrt(sum);
    }

    void declareRanking(ParamSet &params)
    {
        params.declareReal("beta", 2.0, 1.0, 1000.0,
                           "selective pressure of linear ranking; must be > 1 (1 would be uniform, where the "
                           "formula divides by zero)");
        params.declareChoice("rank", "linear", {"linear", "printed"},
                             "rank formula: the linear-ranking inverse CDF with denominator 2(beta-1), or the "
                             "paper's printed Eq. 10 with 2beta-1");
    }

    RankFormula rankFormula(const ParamSet &params)
    {
        return params.choice("rank") == "printed" ? RankFormula::Printed : RankFormula::Linear;
    }

    RankSampler::RankSampler(std::size_t n, double beta, RankFormula formula, const std::string &owner)
      : n_(n)
      , beta_(beta)
    {
        if (!(beta > 1.0))
        {
            std::ostringstream msg;
            msg << owner << ": beta=" << beta << " is invalid; linear ranking needs beta > 1 (its formula divides by "
                << "beta - 1)";
            throw ParamError(msg.str());
        }
        if (n == 0)
            throw ParamError(owner + ": rank selection needs a non-empty population");
        scale_ = formula == RankFormula::Linear ? 1.0 : (2.0 * beta - 1.0) / (2.0 * (beta - 1.0));
        xmax_ = std::min(1.0, 1.0 / (beta - 1.0));
        for (double p : probabilities())
            reachable_ += p > 0.0 ? 1 : 0;
    }

    std::size_t RankSampler::rank(double u) const
    {
        const double b = beta_;
        const double x = (b - std::sqrt(std::max(0.0, b * b - 4.0 * (b - 1.0) * u))) / (2.0 * (b - 1.0));
        const double r = std::floor(static_cast<double>(n_) * x / scale_);
        // Rounding at u -> 1 must not reach a rank of probability zero.
        return std::min(static_cast<std::size_t>(std::max(0.0, r)), reachable_ - 1);
    }

    std::vector<double> RankSampler::probabilities() const
    {
        // x has CDF G(x) = beta x - (beta - 1) x^2 on [0, xmax]; rank k covers x in [k, k+1) * scale / n.
        auto cdf = [&](double x)
        {
            x = std::min(x, xmax_);
            return beta_ * x - (beta_ - 1.0) * x * x;
        };
        std::vector<double> p(n_);
        for (std::size_t k = 0; k < n_; ++k)
            p[k] = cdf(static_cast<double>(k + 1) * scale_ / static_cast<double>(n_)) -
                   cdf(static_cast<double>(k) * scale_ / static_cast<double>(n_));
        return p;
    }

    std::size_t RankSampler::reachable() const
    {
        return reachable_;
    }

    RankSampler populationRanks(const ParamSet &params, std::size_t distinct, const std::string &who)
    {
        RankSampler ranks(static_cast<std::size_t>(params.integer("NP")), params.real("beta"), rankFormula(params),
                          params.owner());
        if (ranks.reachable() < distinct)
            throw ParamError(params.owner() + ": with NP=" + params.text("NP") + ", beta=" + params.text("beta") +
                             " and rank=" + params.text("rank") + " only " + std::to_string(ranks.reachable()) +
                             " rank(s) can be drawn, but " + who + " need " + std::to_string(distinct) +
                             " distinct ones; lower beta or raise NP");
        return ranks;
    }

    Point differenceMutant(std::span<const double> base, std::span<const double> a, std::span<const double> b, double F)
    {
        Point v(base.size());
        for (std::size_t j = 0; j < v.size(); ++j)
            v[j] = base[j] + F * (a[j] - b[j]);
        return v;
    }

    void binomialCrossover(Point &mutant, std::span<const double> reference, double cr, Rng &rng)
    {
        const std::size_t jrand = rng.index(mutant.size());
        for (std::size_t j = 0; j < mutant.size(); ++j)
            if (!(rng.uniform() < cr || j == jrand))
                mutant[j] = reference[j];
    }

    void repairBounds(Point &u, std::span<const double> reference, const Bounds &bounds, BoundRepair repair, Rng &rng)
    {
        for (std::size_t j = 0; j < u.size(); ++j)
        {
            const double lo = bounds.lower[j];
            const double hi = bounds.upper[j];
            if (u[j] >= lo && u[j] <= hi)
                continue;
            if (std::isnan(u[j]))
                u[j] = reference[j];
            else if (repair == BoundRepair::Midpoint)
                u[j] = u[j] < lo ? 0.5 * (lo + reference[j]) : 0.5 * (hi + reference[j]);
            else if (repair == BoundRepair::Clip)
                u[j] = u[j] < lo ? lo : hi;
            else
                u[j] = rng.uniform(lo, hi);
            // The midpoint of two huge in-box values may round or overflow just outside.
            u[j] = std::clamp(u[j], lo, hi);
        }
    }

    Point makeTrial(Point mutant, std::span<const double> reference, double cr, const Bounds &bounds,
                    BoundRepair repair, Rng &rng)
    {
        binomialCrossover(mutant, reference, cr, rng);
        repairBounds(mutant, reference, bounds, repair, rng);
        return mutant;
    }

    Point randOneBinTrial(const Population &pop, std::size_t i, const Settings &settings, const Bounds &bounds,
                          Rng &rng)
    {
        const auto [r1, r2, r3] = drawDistinct<3>([&] { return rng.index(pop.size()); }, {i});
        return makeTrial(differenceMutant(pop.x[r1], pop.x[r2], pop.x[r3], settings.f), pop.x[i], settings.cr, bounds,
                         settings.repair, rng);
    }

    std::vector<Outcome> randOneBinGeneration(ObservedProblem &problem, Population &pop, const Settings &settings,
                                              Rng &rng)
    {
        return evolveGeneration(problem, pop, settings.acceptance,
                                [&](std::size_t i)
                                { return randOneBinTrial(pop, i, settings, problem.bounds(), rng); });
    }

    std::vector<Outcome> selectGreedy(Population &pop, std::vector<Point> trials, std::span<const double> costs,
                                      Acceptance acceptance)
    {
        std::vector<Outcome> outcomes(pop.size(), Outcome::Rejected);
        for (std::size_t i = 0; i < pop.size(); ++i)
        {
            if (costs[i] < pop.f[i])
                outcomes[i] = Outcome::Improved;
            else if (costs[i] == pop.f[i])
                outcomes[i] = Outcome::Tied;
            const bool replace = outcomes[i] == Outcome::Improved ||
                                 (outcomes[i] == Outcome::Tied && acceptance == Acceptance::BetterOrEqual);
            if (replace)
            {
                pop.x[i] = std::move(trials[i]);
                pop.f[i] = costs[i];
            }
        }
        return outcomes;
    }
} // namespace junction::optimizers::de
