#include "junction/problems/Builtins.h"

#include "junction/problems/AnalyticProblem.h"

#include <tuple>

namespace junction
{
    void registerBuiltinProblems(Registry<Problem> &registry)
    {
        using problems::AnalyticProblem;
        using F = AnalyticProblem::Function;
        const std::tuple<const char *, F, const char *> functions[] = {
            {"sphere", F::Sphere, "sum of squares; unimodal, separable"},
            {"ellipsoid", F::Ellipsoid, "ill-conditioned quadratic (condition 1e6); unimodal"},
            {"rosenbrock", F::Rosenbrock, "banana valley; non-separable, optimum at (1, ..., 1)"},
            {"rastrigin", F::Rastrigin, "sphere plus cosine ripples; highly multimodal"},
            {"ackley", F::Ackley, "nearly flat outer region around a deep hole; multimodal"},
            {"griewank", F::Griewank, "product of cosines on a wide quadratic; multimodal"}};
        for (const auto &[name, function, description] : functions)
            registry.add(name, description, AnalyticProblem::parameters,
                         [f = function](const ParamSet &params) // clang 14 cannot capture a binding
                         { return std::make_unique<AnalyticProblem>(f, params); });
    }
} // namespace junction
