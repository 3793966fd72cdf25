#include "junction/optimizers/de/Rbde.h"

namespace junction::optimizers
{
    ParamSet Rbde::parameters()
    {
        ParamSet p("rbde");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        de::declareRanking(p);
        return p;
    }

    Rbde::Rbde(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , ranks_(de::populationRanks(params, 4, "r1, r2, r3 and the target"))
    {
    }

    void Rbde::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        de::sortByCost(pop);
        while (!problem.exhausted())
        {
            de::evolveGeneration(
                problem, pop, settings_.acceptance,
                [&](std::size_t i)
                {
                    const auto [r1, r2, r3] = de::drawDistinct<3>([&] { return ranks_(rng); }, {i});
                    const de::Point v = de::differenceMutant(pop.x[r1], pop.x[r2], pop.x[r3], settings_.f);
                    return de::makeTrial(v, pop.x[i], settings_.cr, problem.bounds(), settings_.repair, rng);
                });
            de::sortByCost(pop);
        }
    }
} // namespace junction::optimizers
