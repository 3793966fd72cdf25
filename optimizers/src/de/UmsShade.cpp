#include "junction/optimizers/de/UmsShade.h"

#include "junction/optimizers/de/DeArchive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace junction::optimizers
{
    std::vector<double> improvementWeights(std::span<const double> improvements)
    {
        const std::size_t n = improvements.size();
        std::vector<double> w(n, 0.0);
        const auto infinite = static_cast<std::size_t>(
            std::count_if(improvements.begin(), improvements.end(), [](double d) { return std::isinf(d); }));
        double sum = 0.0;
        for (double d : improvements)
            sum += std::isinf(d) ? 0.0 : d;
        for (std::size_t k = 0; k < n; ++k)
        {
            if (infinite > 0)
                w[k] = std::isinf(improvements[k]) ? 1.0 / double(infinite) : 0.0;
            else
                w[k] = sum > 0.0 ? improvements[k] / sum : 1.0 / double(n);
        }
        return w;
    }

    double weightedLehmerMean(std::span<const double> values, std::span<const double> weights)
    {
        double num = 0.0, den = 0.0;
        for (std::size_t k = 0; k < values.size(); ++k)
        {
            num += weights[k] * values[k] * values[k];
            den += weights[k] * values[k];
        }
        return num / den;
    }

    ShadeMemory::ShadeMemory(std::size_t size, double cr, double f)
      : cr_(size, cr)
      , f_(size, f)
    {
    }

    ShadeMemory::Sample ShadeMemory::sample(Rng &rng) const
    {
        const std::size_t r = rng.index(cr_.size());
        const double cr = std::clamp(rng.normal(cr_[r], 0.1), 0.0, 1.0);
        double f = rng.cauchy(f_[r], 0.1);
        while (!(f > 0.0))
            f = rng.cauchy(f_[r], 0.1);
        return {cr, std::min(f, 1.0)};
    }

    void ShadeMemory::update(std::span<const double> cr, std::span<const double> f,
                             std::span<const double> improvements)
    {
        if (cr.empty())
            return;
        const std::vector<double> w = improvementWeights(improvements);
        double meanCr = 0.0;
        for (std::size_t k = 0; k < cr.size(); ++k)
            meanCr += w[k] * cr[k];
        cr_[position_] = meanCr;
        f_[position_] = weightedLehmerMean(f, w);
        position_ = (position_ + 1) % cr_.size();
    }

    LipschitzUnderestimate::LipschitzUnderestimate(const de::Population &pop, const Bounds &bounds)
      : bounds_(bounds)
    {
        for (std::size_t k = 0; k < pop.size(); ++k)
            if (std::isfinite(pop.f[k]))
            {
                x_.push_back(&pop.x[k]);
                f_.push_back(pop.f[k]);
            }
        bool distinct = false;
        for (std::size_t a = 0; a < x_.size(); ++a)
            for (std::size_t b = a + 1; b < x_.size(); ++b)
            {
                const double d = de::normalisedDistance(*x_[a], *x_[b], bounds_);
                if (d > 0.0)
                {
                    distinct = true;
                    slope_ = std::max(slope_, std::abs(f_[a] - f_[b]) / d);
                }
            }
        usable_ = distinct && std::isfinite(slope_);
    }

    double LipschitzUnderestimate::operator()(std::span<const double> u) const
    {
        double bound = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < x_.size(); ++k)
            bound = std::max(bound, f_[k] - slope_ * de::normalisedDistance(u, *x_[k], bounds_));
        return bound;
    }

    std::size_t LipschitzUnderestimate::mostPromising(const std::vector<de::Point> &candidates) const
    {
        if (!usable_)
            return 0;
        std::size_t best = 0;
        double lowest = (*this)(candidates[0]);
        for (std::size_t c = 1; c < candidates.size(); ++c)
        {
            const double value = (*this)(candidates[c]);
            if (value < lowest)
            {
                lowest = value;
                best = c;
            }
        }
        return best;
    }

    ParamSet UmsShade::parameters()
    {
        ParamSet p("ums-shade");
        de::Settings::declare(p, 4, "rand/1 needs r1, r2, r3 distinct from the target",
                              {"initial value of every F memory slot", "initial value of every CR memory slot"});
        p.declareInteger("H", 10, 1, 100000, "number of memory slots of the success history");
        p.declareReal("p", 0.2, 0.0, 1.0, "pbest fraction: pbest is uniform among the best max(2, round(p NP))");
        return p;
    }

    UmsShade::UmsShade(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , memorySize_(static_cast<std::size_t>(params.integer("H")))
      , pbest_(params.real("p"))
    {
    }

    void UmsShade::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        const Bounds &bounds = problem.bounds();
        const std::size_t np = settings_.np;
        const std::size_t pbestCount =
            std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(pbest_ * double(np))), 2, np);
        ShadeMemory memory(memorySize_, settings_.cr, settings_.f);
        de::BoundedArchive archive(np, de::ArchiveDeletion::Random);
        de::Population pop = de::randomPopulation(problem, rng, np);
        de::sortByCost(pop);

        while (!problem.exhausted())
        {
            const de::Population parents = pop;
            const LipschitzUnderestimate model(parents, bounds);
            std::vector<ShadeMemory::Sample> samples(np);
            const auto outcomes = de::evolveGeneration(
                problem, pop, settings_.acceptance,
                [&](std::size_t i)
                {
                    samples[i] = memory.sample(rng);
                    const double cr = samples[i].cr;
                    const double F = samples[i].f;
                    const auto &x = parents.x;
                    // current-to-pbest/1 with archive: r1 from P, r2 from P and the archive.
                    const std::size_t pbest = rng.index(pbestCount);
                    const std::size_t r1 = de::drawDistinct<1>([&] { return rng.index(np); }, {i})[0];
                    const std::size_t r2 =
                        de::drawDistinct<1>([&] { return rng.index(np + archive.size()); }, {i, r1})[0];
                    const de::Point &x2 = r2 < np ? x[r2] : archive[r2 - np];
                    de::Point toPbest(x[i].size());
                    for (std::size_t j = 0; j < toPbest.size(); ++j)
                        toPbest[j] = x[i][j] + F * (x[pbest][j] - x[i][j]) + F * (x[r1][j] - x2[j]);
                    const auto [a, b, c] = de::drawDistinct<3>([&] { return rng.index(np); }, {i});
                    const auto [d, e] = de::drawDistinct<2>([&] { return rng.index(np); }, {i});
                    std::vector<de::Point> candidates;
                    candidates.push_back(de::makeTrial(std::move(toPbest), x[i], cr, bounds, settings_.repair, rng));
                    candidates.push_back(de::makeTrial(de::differenceMutant(x[a], x[b], x[c], F), x[i], cr, bounds,
                                                       settings_.repair, rng));
                    candidates.push_back(de::makeTrial(de::differenceMutant(x[0], x[d], x[e], F), x[i], cr, bounds,
                                                       settings_.repair, rng));
                    return std::move(candidates[model.mostPromising(candidates)]);
                });

            std::vector<double> successCr, successF, improvements;
            for (std::size_t i = 0; i < np; ++i)
                if (outcomes[i] == de::Outcome::Improved)
                {
                    successCr.push_back(samples[i].cr);
                    successF.push_back(samples[i].f);
                    improvements.push_back(parents.f[i] - pop.f[i]);
                    archive.insert(parents.x[i], parents.f[i], rng);
                }
            memory.update(successCr, successF, improvements);
            de::sortByCost(pop);
        }
    }
} // namespace junction::optimizers
