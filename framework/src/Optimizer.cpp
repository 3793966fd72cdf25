#include "junction/framework/Optimizer.h"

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
        result.cost = problem.hasBest() ? problem.bestCost() : 0.0;
        result.feasible = problem.hasBest() && problem.best().feasible;
        result.evaluations = problem.evaluations();
        return result;
    }
} // namespace junction
