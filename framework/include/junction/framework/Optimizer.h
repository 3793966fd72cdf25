#pragma once
// The optimizer contract (pagmo's algorithm discipline): declared parameters validated at
// construction, one entry point, same seed gives the same result.

#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Params.h"
#include "junction/framework/Rng.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace junction
{
    struct OptimizationResult
    {
        std::vector<double> x;
        double cost = std::numeric_limits<double>::infinity(); // +inf when nothing was evaluated
        bool feasible = false;
        std::size_t evaluations = 0;
    };

    class Optimizer
    {
    public:
        /** params holds the declared parameters with their final values; its owner is the
            registry name the optimizer was created under. */
        explicit Optimizer(ParamSet params)
          : params_(std::move(params))
        {
        }
        virtual ~Optimizer() = default;

        const std::string &name() const
        {
            return params_.owner();
        }
        const ParamSet &params() const
        {
            return params_;
        }
        /** Deterministic optimizers ignore the Rng; the conformance suite then expects equal
            traces for different seeds. */
        virtual bool isStochastic() const
        {
            return true;
        }

        /** Runs until the optimizer stops or the budget is spent and returns the best point the
            observer saw. Thread-safe: all run state lives in the call. */
        OptimizationResult minimize(ObservedProblem &problem, Rng &rng) const;

    protected:
        /** The algorithm. It may stop by itself or by letting BudgetExhausted propagate. */
        virtual void search(ObservedProblem &problem, Rng &rng) const = 0;

    private:
        ParamSet params_;
    };

    using OptimizerPtr = std::shared_ptr<Optimizer>;
} // namespace junction
