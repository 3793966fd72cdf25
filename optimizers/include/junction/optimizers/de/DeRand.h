#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** DERAND, DE/rand/1/bin (Storn and Price, "Differential Evolution - A Simple and Efficient
        Heuristic for Global Optimization over Continuous Spaces", J. Global Optim. 11, 1997).

        v = x_r1 + F (x_r2 - x_r3) with r1, r2, r3 uniform, distinct and != i (so NP >= 4), binomial
        crossover with x_i and jrand, one-to-one greedy selection, synchronous generations.
        Defaults are the RADES paper's comparison settings (NP = 10, F = 0.7, CR = 0.5) with
        RobustOptimizer's derand1bin.m details: strict acceptance and midpoint bound repair toward
        x_i (both declared parameters). */
    class DeRand : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit DeRand(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
    };
} // namespace junction::optimizers
