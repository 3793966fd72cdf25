#include "junction/optimizers/de/Rades.h"

#include <optional>

namespace junction::optimizers
{
    ParamSet Rades::parameters()
    {
        ParamSet p("rades");
        de::Settings::declare(p, 3, "r1, r2 and the target must be distinct");
        p.declareInteger("Q", 128, 0, 1000000000,
                         "stagnation threshold: a target that failed more than Q times in "
                         "a row samples from the archive");
        de::declareRanking(p);
        p.declareChoice("archiveInit", "copy", {"copy", "empty"},
                        "the archive starts as a copy of the initial population, or empty");
        p.declareChoice("archiveDeletion", "fifo", {"fifo", "random"},
                        "a full archive overwrites its oldest member, or a random one");
        p.declareChoice("archiveReference", "slot", {"slot", "random"},
                        "reference vector of a stagnated target i: archive slot i, or a random member");
        return p;
    }

    Rades::Rades(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
      , stagnationLimit_(static_cast<std::size_t>(params.integer("Q")))
      , populationRanks_(de::populationRanks(params, 3, "r1, r2 and the target"))
      , beta_(params.real("beta"))
      , formula_(de::rankFormula(params))
      , copyInitialPopulation_(params.choice("archiveInit") == "copy")
      , deletion_(params.choice("archiveDeletion") == "fifo" ? de::ArchiveDeletion::Fifo : de::ArchiveDeletion::Random)
      , slotReference_(params.choice("archiveReference") == "slot")
    {
    }

    void Rades::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        const Bounds &bounds = problem.bounds();

        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        de::BoundedArchive archive(settings_.np, deletion_);
        if (copyInitialPopulation_)
            for (std::size_t i = 0; i < settings_.np; ++i)
                archive.insert(pop.x[i], pop.f[i], rng);
        std::vector<std::size_t> stagnation(settings_.np, 0);
        de::sortByCost(pop);

        while (!problem.exhausted())
        {
            const std::vector<std::size_t> ranked = archive.rankedSlots();
            std::optional<de::RankSampler> archiveRanks;
            if (archive.size() >= 2)
                archiveRanks.emplace(archive.size(), beta_, formula_, name());
            const bool archiveUsable = archiveRanks && archiveRanks->reachable() >= 2;

            const auto outcomes = de::evolveGeneration(
                problem, pop, settings_.acceptance,
                [&](std::size_t i)
                {
                    if (stagnation[i] <= stagnationLimit_ || !archiveUsable)
                    {
                        const auto [r1, r2] = de::drawDistinct<2>([&] { return populationRanks_(rng); }, {i});
                        const de::Point v = de::differenceMutant(pop.x[0], pop.x[r1], pop.x[r2], settings_.f);
                        return de::makeTrial(v, pop.x[i], settings_.cr, bounds, settings_.repair, rng);
                    }
                    const auto [a1, a2] = de::drawDistinct<2>([&] { return (*archiveRanks)(rng); }, {});
                    const std::size_t reference = slotReference_ ? i % archive.size() : rng.index(archive.size());
                    const de::Point v =
                        de::differenceMutant(archive[ranked[0]], archive[ranked[a1]], archive[ranked[a2]], settings_.f);
                    return de::makeTrial(v, archive[reference], settings_.cr, bounds, settings_.repair, rng);
                });

            de::recordOutcomes(outcomes, pop, archive, stagnation, rng);
            de::permute(stagnation, de::sortByCost(pop));
        }
    }
} // namespace junction::optimizers
