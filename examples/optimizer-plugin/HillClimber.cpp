// A (1+1) hill climber with a fixed Gaussian step, registered from a plugin as
// "example.hill-climber". Rechenberg's (1+1)-ES without step adaptation (Evolutionsstrategie, 1973).

#include <algorithm>
#include <junction/framework/Plugin.h>

namespace
{
    class HillClimber : public junction::Optimizer
    {
    public:
        static junction::ParamSet parameters()
        {
            junction::ParamSet p;
            p.declareReal("step", 0.1, 1e-9, 1.0, "standard deviation of a move, as a fraction of the box width");
            return p;
        }

        explicit HillClimber(const junction::ParamSet &params)
          : Optimizer(params)
          , step_(params.real("step"))
        {
        }

    protected:
        void search(junction::ObservedProblem &problem, junction::Rng &rng) const override
        {
            const junction::Bounds &b = problem.bounds();
            std::vector<double> x(problem.dimension());
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = rng.uniform(b.lower[j], b.upper[j]);
            double fx = problem.evaluate(x);
            std::vector<double> y(x.size());
            while (!problem.exhausted())
            {
                for (std::size_t j = 0; j < x.size(); ++j)
                    y[j] =
                        std::clamp(x[j] + rng.normal(0.0, step_ * (b.upper[j] - b.lower[j])), b.lower[j], b.upper[j]);
                const double fy = problem.evaluate(y);
                if (fy <= fx)
                {
                    x.swap(y);
                    fx = fy;
                }
            }
        }

    private:
        double step_;
    };
} // namespace

JUNCTION_PLUGIN(registries)
{
    registries.optimizers.add<HillClimber>("example.hill-climber", "(1+1) hill climber with a Gaussian step (plugin)");
}
