#include "junction/optimizers/RandomSearch.h"

namespace junction::optimizers
{
    ParamSet RandomSearch::parameters()
    {
        return ParamSet("random-search");
    }

    RandomSearch::RandomSearch(const ParamSet &params)
      : Optimizer(params)
    {
    }

    void RandomSearch::search(ObservedProblem &problem, Rng &rng) const
    {
        const Bounds &b = problem.bounds();
        std::vector<double> x(problem.dimension());
        while (!problem.exhausted())
        {
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = rng.uniform(b.lower[j], b.upper[j]);
            problem.evaluate(x);
        }
    }
} // namespace junction::optimizers
