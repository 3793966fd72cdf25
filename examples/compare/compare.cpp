// examples/compare: an ompl::tools::Benchmark of Junction's planners (dRRT* on the default lattices,
// prioritized planning PP) beside OMPL's RRTConnect on the composite problem of a scenario; writes
// OMPL's benchmark log, which ompl_benchmark_statistics.py reads (docs/examples.md).
//   compare [SCENARIO [SECONDS [RUNS [LOG [simplify]]]]]   e.g. compare paper-3 1 2 compare.log
// With `simplify`, OMPL's PathSimplifier shortens every path before it is checked.

#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PlannerRegistry.h"
#include "junction/planners/ReferencePlanner.h"

#include <iostream>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <string>

int main(int argc, char **argv)
{
    using namespace junction;
    const std::string name = argc > 1 ? argv[1] : "paper-3";
    const double seconds = argc > 2 ? std::stod(argv[2]) : 1.0;
    const unsigned runs = argc > 3 ? unsigned(std::stoul(argv[3])) : 2;
    const std::string log = argc > 4 ? argv[4] : "compare.log";
    const bool simplify = argc > 5 && std::string(argv[5]) == "simplify";
    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        planners::PlannerRegistry registry("planner");
        planners::registerBuiltinPlanners(registry);

        const planners::CentralizedProblem problem(planners::resolveScenario(name, planners::referencePlanner()));
        ompl::tools::Benchmark benchmark(problem.setup(), name);
        for (const std::string spec : {"dRRT*", "PP", "RRTConnect"})
            benchmark.addPlanner(
                planners::allocatePlanner(registry, spec, planners::PlannerContext{&problem, nullptr}));
        problem.setup().setPlanner(planners::allocatePlanner(registry, "RRTConnect", {&problem, nullptr}));
        // Junction's own check of every path found: the independent validator on the composite path.
        std::size_t validated = 0, solved = 0;
        benchmark.setPostRunEvent(
            [&](const ompl::base::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                if (!problem.setup().haveExactSolutionPath())
                    return;
                ++solved;
                const planners::PathCheck check =
                    planners::checkCompositePath(problem, problem.setup().getSolutionPath());
                validated += check.validated ? 1 : 0;
                run["validated BOOLEAN"] = std::to_string(check.validated ? 1 : 0);
                std::cout << planner->getName() << ": sum of lengths " << check.sumLength << ", makespan "
                          << check.makespan;
                if (!check.validated)
                    std::cout << " (rejected: " << check.reason << ")";
                std::cout << "\n";
            });
        // Raw paths by default, as junction compare reports them (the PathSimplifier shortcuts the lattice
        // paths); the problem's SimpleSetup has a simplifier (CentralizedProblem), which Benchmark needs.
        benchmark.benchmark(ompl::tools::Benchmark::Request(seconds, 4096.0, runs, 0.05, false, false, simplify));
        if (!benchmark.saveResultsToFile(log.c_str()))
            throw std::runtime_error("cannot write " + log);
        std::cout << name << ": " << solved << " of " << 3 * runs << " runs solved, " << validated << " validated; log "
                  << log << "\n";
        return solved > 0 && validated == solved ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "compare: error: " << e.what() << "\n";
        return 1;
    }
}
