#include "junction/framework/Optimizer.h"

#include <limits>

namespace junction
{
    OptimizationResult Optimizer::minimize(ObservedProblem &problem, Rng &rng) const
    {
        try
        {
            search(problem, rng);
        }
        catch (const BudgetExhausted &)
        {
            // Normal termination for optimizers that run until the observer refuses.
        }
        OptimizationResult result;
        result.x = problem.bestX();
        // No evaluation, no cost: +inf, which every output writes as null ("no evaluation").
        result.cost = problem.hasBest() ? problem.bestCost() : std::numeric_limits<double>::infinity();
        result.feasible = problem.hasBest() && problem.best().feasible;
        result.evaluations = problem.evaluations();
        return result;
    }
} // namespace junction
