#include "junction/optimizers/de/Obde.h"

#include "junction/optimizers/de/Opposition.h"

namespace junction::optimizers
{
    namespace
    {
        /** Evaluates the opposites of every point in the interval and keeps the np best of both. */
        void keepBestWithOpposites(ObservedProblem &problem, de::Population &pop, const de::Interval &interval)
        {
            de::Population opposites;
            for (const de::Point &x : pop.x)
                opposites.x.push_back(de::opposite(x, interval));
            opposites.f = de::evaluateAll(problem, opposites.x);
            const std::size_t np = pop.size();
            de::keepBest(pop, std::move(opposites), np);
        }
    } // namespace

    ParamSet Obde::parameters()
    {
        ParamSet p("obde");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        p.declareReal("Jr", 0.3, 0.0, 1.0, "jumping rate: probability of an opposition step after a generation");
        return p;
    }

    Obde::Obde(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , jumpingRate_(params.real("Jr"))
    {
    }

    void Obde::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        keepBestWithOpposites(problem, pop, problem.bounds());
        while (!problem.exhausted())
        {
            de::randOneBinGeneration(problem, pop, settings_, rng);
            if (rng.uniform() < jumpingRate_)
                keepBestWithOpposites(problem, pop, de::extent(pop.x));
        }
    }
} // namespace junction::optimizers
