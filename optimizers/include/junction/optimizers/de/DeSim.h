#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** DESIM, differential evolution with similarity-based mutant vector generation (probable
        source: Segredo, Lalla-Ruiz and Hart, "A novel similarity-based mutant vector generation
        strategy for differential evolution", GECCO 2018; no copy or code was available).

        Reconstruction of the described idea: DE/rand/1/bin where, for target i, the other members
        are ordered by box-normalised Euclidean distance to x_i (nearest first) and r1, r2, r3 are
        drawn uniformly, distinct, from a window of that order. The window holds
        max(3, round(window * (NP - 1))) members and slides with the spent fraction
        t = FEs / MaxFEs of the budget from the farthest members (t = 0, exploration) to the
        nearest (t = 1, exploitation); see similarityWindowStart. All three donors, base included,
        come from the window. NP >= 4. Defaults: NP = 10, F = 0.7, CR = 0.5 (the RADES paper's
        comparison settings), window = 0.5. */
    class DeSim : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit DeSim(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        double window_;
    };

    /** The other members' indices sorted by normalised distance to x_i, nearest first (stable). */
    std::vector<std::size_t> similarityOrder(const std::vector<de::Point> &points, std::size_t i, const Bounds &bounds);

    /** First position of a window of `width` out of `candidates` ordered near to far, at budget
        fraction `progress` in [0, 1]: candidates - width at 0 (the farthest), 0 at 1 (the nearest). */
    std::size_t similarityWindowStart(double progress, std::size_t candidates, std::size_t width);
} // namespace junction::optimizers
