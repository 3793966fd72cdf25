#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** RBDE, rank-based differential evolution (Sutton, Lunacek and Whitley, "Differential
        Evolution and Non-separability: Using Selective Pressure to Focus Search", GECCO 2007).

        The population is sorted best first every generation and all three donors of
        v = x_r1 + F (x_r2 - x_r3) are drawn by linear ranking with selective pressure beta,
        distinct and != i (so NP >= 4 and at least four ranks must be reachable); binomial crossover
        with x_i, greedy selection. Follows RobustOptimizer's rbdebin.m (strict acceptance, midpoint
        repair) with the RADES paper's comparison settings NP = 10, F = 0.7, CR = 0.5, beta = 2
        (the toolbox uses beta = 3). `rank=printed` switches to the RADES paper's Eq. 10 as printed. */
    class Rbde : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit Rbde(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        de::RankSampler ranks_;
    };
} // namespace junction::optimizers
