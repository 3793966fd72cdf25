#include "junction/optimizers/de/Desps.h"

namespace junction::optimizers
{
    ParamSet Desps::parameters()
    {
        ParamSet p("desps");
        de::Settings::declare(p, 4, "r1, r2, r3 and the target must be distinct");
        p.declareInteger("Q", 128, 0, 1000000000,
                         "stagnation threshold: a target that failed more than Q times in a row takes its parents "
                         "from the archive of successful trials");
        return p;
    }

    Desps::Desps(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , stagnationLimit_(static_cast<std::size_t>(params.integer("Q")))
    {
    }

    void Desps::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        de::BoundedArchive archive(settings_.np, de::ArchiveDeletion::Fifo);
        for (std::size_t i = 0; i < settings_.np; ++i)
            archive.insert(pop.x[i], pop.f[i], rng);
        std::vector<std::size_t> failures(settings_.np, 0);
        de::sortByCost(pop);

        while (!problem.exhausted())
        {
            const auto outcomes = de::evolveGeneration(
                problem, pop, settings_.acceptance,
                [&](std::size_t i)
                {
                    if (failures[i] <= stagnationLimit_)
                        return de::randOneBinTrial(pop, i, settings_, problem.bounds(), rng);
                    const auto [r1, r2, r3] = de::drawDistinct<3>([&] { return rng.index(settings_.np); }, {i});
                    const de::Point v = de::differenceMutant(archive[r1], archive[r2], archive[r3], settings_.f);
                    return de::makeTrial(v, archive[i], settings_.cr, problem.bounds(), settings_.repair, rng);
                });
            de::recordOutcomes(outcomes, pop, archive, failures, rng);
            de::permute(failures, de::sortByCost(pop));
        }
    }
} // namespace junction::optimizers
