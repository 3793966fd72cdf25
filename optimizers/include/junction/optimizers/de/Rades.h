#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeArchive.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** RADES, rank-based differential evolution with a successful archive (Parque, "A Hybrid
        Evolutionary Approach for Multi Robot Coordinated Planning at Intersections", arXiv
        2412.01082, Algorithm 1 and Eqs. 6-12).

        Per generation, on the population sorted best first: for target i with stagnation counter
        q_i <= Q the mutant is x_best + F (x_r1 - x_r2) and the reference vector is x_i; for q_i > Q
        it is A_best + F (A_r1 - A_r2) with the archive's reference member. r1 != r2 are drawn by
        linear ranking (Eq. 10) and also differ from i in the population branch (as in
        RobustOptimizer's rbde_sps.m), so NP >= 3. Binomial crossover with jrand (Eqs. 11-12) mixes
        mutant and reference, then out-of-box coordinates are repaired. A trial that beats its
        parent replaces it, enters the archive (bounded by |P|) and resets q_i; otherwise q_i grows.

        Reconstructed choices (declared parameters, defaults in brackets):
        - rank [linear]: Eq. 10 as printed divides by 2beta-1, which at beta = 2 only reaches the
          top two thirds; linear ranking (Sutton et al. 2007) divides by 2(beta-1). `printed` keeps
          the paper's text.
        - archiveInit [copy]: the archive starts as a copy of the initial population (rbde_sps.m);
          `empty` fills it with successes only and uses the population branch until it holds two
          members that can be drawn distinct.
        - archiveDeletion [fifo]: a full archive overwrites its oldest member; `random` overwrites a
          random one.
        - archiveReference [slot]: the reference vector of a stagnated target i is archive slot i
          (i mod |A| while a lazily filled archive is smaller), not a rank; `random` picks any member.
        - accept [better]: Eq. 6's strict <; with better-or-equal a tie moves x_i but still counts as
          a failure (q_i + 1, no archive entry).
        - repair [midpoint]: halfway between the violated bound and the reference vector.
        Generations are synchronous: mutants use the population and archive as they were at the
        start of the generation, and the archive takes the generation's successes in index order.
        With the paper's NP = 10, MaxFEs = 300 at most 29 generations run, so q_i <= 29 < Q = 128 and
        the archive branch never runs; it needs a small Q to matter. */
    class Rades : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit Rades(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        std::size_t stagnationLimit_;
        de::RankSampler populationRanks_;
        double beta_; // the archive's sampler is rebuilt for its current size
        de::RankFormula formula_;
        bool copyInitialPopulation_;
        de::ArchiveDeletion deletion_;
        bool slotReference_;
    };
} // namespace junction::optimizers
