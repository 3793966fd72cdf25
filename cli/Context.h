#pragma once
// What every subcommand shares: the registries (optimizers, problems, planners) with built-ins and
// loaded plugins.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Plugin.h"
#include "junction/framework/Problem.h"
#include "junction/framework/Registry.h"
#include "junction/planners/PlannerRegistry.h"

#include <string>
#include <vector>

namespace junction::cli
{
    /** A usage error found after parsing (e.g. a value given twice): main prints
        "junction: error: <message>" and exits with code 2. */
    class UsageError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct Context
    {
        Registry<Optimizer> optimizers{"optimizer"};
        Registry<Problem> problems{"problem"};
        planners::PlannerRegistry planners{"planner"};
        std::vector<std::string> plugins; // paths given with --plugin

        /** Registers the built-ins, then loads every plugin in `plugins`. */
        void initialize();
    };
} // namespace junction::cli
