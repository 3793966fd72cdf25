#pragma once

#include "junction/framework/Optimizer.h"

namespace junction::optimizers
{
    /** Pure random search: uniform samples in the box until the budget is spent. The baseline
        every study keeps (Brooks, "A discussion of random methods for seeking maxima", 1958). */
    class RandomSearch : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit RandomSearch(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;
    };
} // namespace junction::optimizers
