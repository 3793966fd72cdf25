#include "junction/optimizers/de/DeSim.h"

#include <algorithm>
#include <cmath>

namespace junction::optimizers
{
    std::vector<std::size_t> similarityOrder(const std::vector<de::Point> &points, std::size_t i, const Bounds &bounds)
    {
        std::vector<std::size_t> others;
        std::vector<double> distance;
        for (std::size_t k = 0; k < points.size(); ++k)
            if (k != i)
            {
                others.push_back(k);
                distance.push_back(de::normalisedDistance(points[i], points[k], bounds));
            }
        std::vector<std::size_t> order;
        for (std::size_t position : de::ascendingOrder(distance))
            order.push_back(others[position]);
        return order;
    }

    std::size_t similarityWindowStart(double progress, std::size_t candidates, std::size_t width)
    {
        const double t = std::clamp(progress, 0.0, 1.0);
        return static_cast<std::size_t>(std::lround((1.0 - t) * static_cast<double>(candidates - width)));
    }

    ParamSet DeSim::parameters()
    {
        ParamSet p("desim");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        p.declareReal("window", 0.5, 0.0, 1.0,
                      "fraction of the other members in the similarity window (at least 3), which slides from "
                      "the farthest to the nearest as the budget is spent");
        return p;
    }

    DeSim::DeSim(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , window_(params.real("window"))
    {
    }

    void DeSim::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        const std::size_t candidates = settings_.np - 1;
        const std::size_t width = std::clamp<std::size_t>(
            static_cast<std::size_t>(std::lround(window_ * static_cast<double>(candidates))), 3, candidates);
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        while (!problem.exhausted())
        {
            const double progress = static_cast<double>(problem.evaluations()) / static_cast<double>(problem.budget());
            const std::size_t start = similarityWindowStart(progress, candidates, width);
            de::evolveGeneration(
                problem, pop, settings_.acceptance,
                [&](std::size_t i)
                {
                    const std::vector<std::size_t> order = similarityOrder(pop.x, i, problem.bounds());
                    const auto [a, b, c] = de::drawDistinct<3>([&] { return order[start + rng.index(width)]; }, {});
                    const de::Point v = de::differenceMutant(pop.x[a], pop.x[b], pop.x[c], settings_.f);
                    return de::makeTrial(v, pop.x[i], settings_.cr, problem.bounds(), settings_.repair, rng);
                });
        }
    }
} // namespace junction::optimizers
