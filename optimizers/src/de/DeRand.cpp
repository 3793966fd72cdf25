#include "junction/optimizers/de/DeRand.h"

namespace junction::optimizers
{
    ParamSet DeRand::parameters()
    {
        ParamSet p("derand");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        return p;
    }

    DeRand::DeRand(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
    {
    }

    void DeRand::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        while (!problem.exhausted())
            de::randOneBinGeneration(problem, pop, settings_, rng);
    }
} // namespace junction::optimizers
