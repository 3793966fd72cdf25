// examples/custom-problem: a problem of your own through the registry. It declares its parameters
// once (default, range, help), is registered under a name beside the built-ins, created from a spec
// string with validated values, and solved by every registered optimizer (docs/examples.md).
//   custom_problem [FES]

#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"

#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
    using namespace junction;

    /** Where should a depot stand? The sum of distances to `sites` points on a circle of radius
        `radius` (a Fermat-Weber problem); its optimum is the centre, cost sites * radius. */
    class DepotProblem : public Problem
    {
    public:
        static ParamSet parameters()
        {
            ParamSet p;
            p.declareInteger("sites", 5, 3, 1000, "points on the circle");
            p.declareReal("radius", 10.0, 0.1, 1e6, "radius of the circle");
            return p;
        }

        explicit DepotProblem(const ParamSet &params)
          : sites_(int(params.integer("sites")))
          , radius_(params.real("radius"))
        {
            bounds_.lower = {-2.0 * radius_, -2.0 * radius_};
            bounds_.upper = {2.0 * radius_, 2.0 * radius_};
        }

        std::string name() const override
        {
            return "example.depot";
        }
        const Bounds &bounds() const override
        {
            return bounds_;
        }
        ThreadSafety threadSafety() const override
        {
            return ThreadSafety::Constant; // evaluate() touches no state
        }
        Evaluation evaluate(std::span<const double> x) const override
        {
            Evaluation e;
            for (int k = 0; k < sites_; ++k)
            {
                const double a = 2.0 * 3.141592653589793 * k / sites_;
                e.cost += std::hypot(x[0] - radius_ * std::cos(a), x[1] - radius_ * std::sin(a));
            }
            e.metrics["distance_from_centre"] = std::hypot(x[0], x[1]);
            return e;
        }

    private:
        int sites_;
        double radius_;
        Bounds bounds_;
    };
} // namespace

int main(int argc, char **argv)
{
    const std::size_t fes = argc > 1 ? std::stoul(argv[1]) : 2000;
    try
    {
        Registry<Problem> problems("problem");
        problems.add<DepotProblem>("example.depot", "a depot for sites on a circle (Fermat-Weber)");
        Registry<Optimizer> optimizers("optimizer");
        registerBuiltinOptimizers(optimizers);

        const auto problem = problems.create("example.depot:sites=7,radius=20");
        const double optimum = 7 * 20.0;
        int failures = 0;
        for (const std::string spec : {"rades", "derand", "random-search"})
        {
            const auto optimizer = optimizers.create(spec);
            ObservedProblem observed(*problem, fes);
            Rng rng(1);
            const OptimizationResult r = optimizer->minimize(observed, rng);
            const double gap = r.cost - optimum;
            std::cout << std::setw(14) << spec << ": cost " << std::setprecision(8) << r.cost << " (optimum " << optimum
                      << ", gap " << std::setprecision(3) << gap << ") after " << r.evaluations << " evaluations\n";
            failures += spec != "random-search" && gap > 1e-3 ? 1 : 0;
        }
        try
        {
            problems.create("example.depot:sites=2");
        }
        catch (const std::exception &e)
        {
            std::cout << "a bad value is refused by name: " << e.what() << "\n";
        }
        return failures == 0 ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "custom_problem: error: " << e.what() << "\n";
        return 1;
    }
}
