#pragma once
// A stand-in optimizer for tests that do not link the optimizers library: uniform random points of
// the box until the budget (or a planner's time) is spent.

#include "junction/framework/Optimizer.h"

#include <vector>

namespace junction::test
{
    class UniformPoints : public Optimizer
    {
    public:
        static ParamSet parameters()
        {
            return ParamSet();
        }
        explicit UniformPoints(const ParamSet &params)
          : Optimizer(params)
        {
        }

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override
        {
            std::vector<double> x(problem.dimension());
            for (;;)
            {
                for (std::size_t i = 0; i < x.size(); ++i)
                    x[i] = rng.uniform(problem.bounds().lower[i], problem.bounds().upper[i]);
                problem.evaluate(x);
            }
        }
    };
} // namespace junction::test
