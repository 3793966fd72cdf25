#include "Context.h"

#include "junction/optimizers/Builtins.h"
#include "junction/planners/LatticeRoadmapProblem.h"
#include "junction/problems/Builtins.h"

namespace junction::cli
{
    void Context::initialize()
    {
        registerBuiltinOptimizers(optimizers);
        registerBuiltinProblems(problems);
        planners::registerPlanningProblems(problems);
        for (const auto &path : plugins)
            loadPlugin(path, {optimizers, problems});
    }
} // namespace junction::cli
