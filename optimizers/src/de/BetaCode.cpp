#include "junction/optimizers/de/BetaCode.h"

namespace junction::optimizers
{
    ParamSet BetaCode::parameters()
    {
        ParamSet p("betacode");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        p.declareReal("Jr", 0.3, 0.0, 1.0, "probability of a beta-opposition step after a generation");
        p.declareReal("kappa", 10.0, 2.0, 1e6,
                      "concentration of the beta distribution around its mode (2 = uniform in the interval)");
        p.declareReal("threshold", 0.1, 0.0, 1.0,
                      "diversity (power mean of normalised RMS distances) at or above which opposites are far, "
                      "below which they are near");
        p.declareReal("dimensionRate", 0.5, 0.0, 1.0,
                      "probability that an opposite changes a coordinate (at least one always changes)");
        return p;
    }

    BetaCode::BetaCode(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , jumpingRate_(params.real("Jr"))
      , kappa_(params.real("kappa"))
      , threshold_(params.real("threshold"))
      , dimensionRate_(params.real("dimensionRate"))
    {
    }

    void BetaCode::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        const Bounds &bounds = problem.bounds();
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        while (!problem.exhausted())
        {
            de::randOneBinGeneration(problem, pop, settings_, rng);
            if (!(rng.uniform() < jumpingRate_))
                continue;
            const de::Interval range = de::extent(pop.x);
            const de::OppositionMode mode = de::populationDiversity(pop.x, bounds) >= threshold_
                                                ? de::OppositionMode::Far
                                                : de::OppositionMode::Near;
            std::vector<de::Point> opposites;
            for (const de::Point &x : pop.x)
                opposites.push_back(de::betaOpposite(x, range, mode, kappa_, dimensionRate_, rng));
            const std::vector<double> costs = de::evaluateAll(problem, opposites);
            de::selectGreedy(pop, std::move(opposites), costs, settings_.acceptance);
        }
    }
} // namespace junction::optimizers
