#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"
#include "junction/optimizers/de/Opposition.h"

namespace junction::optimizers
{
    /** BETACODE, differential evolution with stochastic opposition-based learning using a beta
        distribution (Park and Lee, "Stochastic Opposition-Based Learning Using a Beta Distribution
        in Differential Evolution", IEEE Trans. Cybern. 46(10), 2016).

        No code or equations of BetaCOBL were available; the verified facts are that it draws
        opposites from beta distributions, switches between them by a power-mean diversity
        measure (O(NP^2 D)), changes only part of the dimensions and treats variables
        independently. This is a reconstruction of those facts:
        - DE/rand/1/bin generations (NP >= 4), as iBetaCOBL was evaluated on.
        - After a generation, with probability Jr, every member gets one beta opposite inside the
          population's current extent [MIN_j, MAX_j] (ODE's dynamic interval, so no repair):
          per coordinate with probability dimensionRate (at least one), y ~ Beta with mode
          1 - y (far) or (y + 1/2)/2 (near) and concentration kappa (de::betaOpposite).
        - Selection switching: far opposites while the diversity de::populationDiversity is at
          least `threshold` (a spread population explores), near ones once it has converged below
          it (far opposites of a converged population would mostly waste evaluations).
        - Each opposite competes one-to-one with its member (greedy selection, NP FEs per jump).
        Defaults: NP = 10, F = 0.7, CR = 0.5 (the RADES paper's comparison settings), Jr = 0.3,
        kappa = 10, threshold = 0.1, dimensionRate = 0.5. */
    class BetaCode : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit BetaCode(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        double jumpingRate_;
        double kappa_;
        double threshold_;
        double dimensionRate_;
    };
} // namespace junction::optimizers
