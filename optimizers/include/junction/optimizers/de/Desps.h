#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeArchive.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** DESPS, DE/rand/1/bin with successful-parent selection (Guo, Yang, Hsu and Tsai, "Improving
        Differential Evolution With a Successful-Parent-Selecting Framework", IEEE TEVC 19(5), 2015),
        following RobustOptimizer's derand1bin_sps.m.

        An archive of the NP most recent successful trials starts as a copy of the initial
        population and is overwritten first in, first out. A target whose consecutive-failure
        counter exceeds Q draws its parents from the archive instead of the population:
        v = A_r1 + F (A_r2 - A_r3) with reference vector A_i (slot indices, r1, r2, r3 distinct and
        != i); otherwise DE/rand/1 on the population with reference x_i. The population is sorted
        after each generation, carrying the counters. Defaults are the RADES paper's comparison
        settings NP = 10, F = 0.7, CR = 0.5, Q = 128 (the toolbox uses Q = 70 with NP = 100). */
    class Desps : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit Desps(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        std::size_t stagnationLimit_;
    };
} // namespace junction::optimizers
