#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** OBDE, opposition-based differential evolution (Rahnamayan, Tizhoosh and Salama,
        "Opposition-Based Differential Evolution", IEEE TEVC 12(1), 2008).

        Initialisation evaluates NP uniform points and their static opposites a + b - x (2 NP FEs)
        and keeps the NP fittest. Each generation is DE/rand/1/bin (r1, r2, r3 distinct and != i,
        so NP >= 4); afterwards, with probability Jr, generation jumping evaluates the dynamic
        opposites MIN_j + MAX_j - x_ij over the population's current extent (NP FEs, always inside
        the box) and keeps the NP fittest of the union. Defaults: the RADES paper's comparison
        settings NP = 10, F = 0.7, CR = 0.5 with the ODE paper's Jr = 0.3. */
    class Obde : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit Obde(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        double jumpingRate_;
    };
} // namespace junction::optimizers
