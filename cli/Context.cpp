#include "Context.h"

#include "junction/optimizers/Builtins.h"
#include "junction/problems/Builtins.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"
#include "junction/problems/lattice/OptimizerPlanner.h"

#include <ompl/util/Console.h>

namespace junction::cli
{
    void Context::initialize()
    {
        // OMPL's Info lines (the reference planner of a scenario file, every planner's setup) are noise
        // in a command's output; warnings and errors still show.
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        registerBuiltinOptimizers(optimizers);
        registerBuiltinProblems(problems);
        problems::registerPlanningProblems(problems);
        planners::registerBuiltinPlanners(planners);
        PluginRegistries registries{optimizers, problems};
        registries.offer(planners);
        for (const auto &path : plugins)
            loadPlugin(path, registries);
        // After the plugins, so that the optimizer planners offer their optimizers too.
        problems::registerOptimizerPlanners(planners, optimizers);
    }
} // namespace junction::cli
