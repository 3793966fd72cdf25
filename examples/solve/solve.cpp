// examples/solve: load a scenario, run RADES on its lattice problem, write the plan and validate it
// again from the file, as `junction solve` does (docs/examples.md).
//   solve [SCENARIO [FES [OUT]]]      e.g. solve paper-3 30 solution.json

#include "junction/problems/lattice/Solve.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/Registry.h"
#include "junction/optimizers/Builtins.h"
#include "junction/planners/ReferencePlanner.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <iostream>
#include <string>

int main(int argc, char **argv)
{
    using namespace junction;
    const std::string name = argc > 1 ? argv[1] : "paper-3";
    const std::size_t fes = argc > 2 ? std::stoul(argv[2]) : 30;
    const std::string out = argc > 3 ? argv[3] : "solution.json";
    try
    {
        Registry<Optimizer> optimizers("optimizer");
        registerBuiltinOptimizers(optimizers);
        Registry<Problem> problemRegistry("problem");
        problems::registerPlanningProblems(problemRegistry);

        // Robots without a reference path get one from the reference planner (RRT-Connect).
        const planners::Scenario scenario = planners::resolveScenario(name, planners::referencePlanner());
        problems::LatticeRoadmapProblem problem(scenario, problemRegistry.parameters("lattice"));
        const auto rades = optimizers.create("rades");

        problems::SolveSettings settings;
        settings.budget = fes;
        settings.seed = 1;
        const problems::SolveResult result = problems::solve(problem, *rades, settings);
        if (!result.feasible)
        {
            std::cerr << "solve: no feasible plan for " << name << " within " << fes << " evaluations\n";
            return 1;
        }
        writeFileAtomically(out, result.solutionText);

        const planners::ValidationReport check = planners::validateSolution(planners::readSolution(out));
        std::cout << name << ": " << scenario.robots.size() << " robots, sum of lengths " << result.plan.cost
                  << ", makespan " << check.makespan << ", min clearance " << check.minClearance << ", "
                  << (check.valid ? "valid" : "INVALID: " + check.reason) << "; written " << out << "\n";
        return check.valid ? 0 : 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "solve: error: " << e.what() << "\n";
        return 1;
    }
}
