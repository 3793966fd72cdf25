#pragma once
// The solve use case (Parque, Eq. 1 end to end): an optimizer searches x = (b_1, h_1, ..., b_N, h_N)
// of a LatticeRoadmapProblem; the plan of the best feasible x becomes a solution that has passed
// the independent validator after a round trip through its own JSON text. `junction solve`,
// OptimizerPlanner and the tests call it; writing files and pictures is the caller's part.

#include "junction/framework/ObservedProblem.h"
#include "junction/framework/Optimizer.h"
#include "junction/planners/scenario/Solution.h"
#include "junction/problems/lattice/LatticeRoadmapProblem.h"

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace junction::problems
{
    struct SolveSettings
    {
        std::size_t budget = 300; // evaluations (MaxFEs)
        std::uint64_t seed = 1;   // run seed of the optimizer and of dRRT*'s streams
        /** Called after every evaluation (progress, anytime cost). */
        ObservedProblem::Listener listener;
        /** Asked before every evaluation: true ends the search as a spent budget would. */
        std::function<bool()> stop;
        /** Wall-time budget of the search in seconds (ObservedProblem::setTimeLimit); 0 is none. */
        double timeLimit = 0.0;
        /** Keys added to solution.json beside the contract's (optimizer, versions, ...). */
        nlohmann::json extra = nlohmann::json::object();
    };

    struct SolveResult
    {
        OptimizationResult optimization;       // best x and cost, evaluations made
        std::vector<double> trace;             // best-so-far cost after each evaluation
        std::map<std::string, double> metrics; // of the best evaluation
        double seconds = 0.0;                  // wall time of the search
        bool stoppedByTimeLimit = false;       // the time limit ended the search before its budget
        /** A validated solution was found; otherwise plan, solution and check are empty. */
        bool feasible = false;
        LatticePlan plan; // the best feasible evaluation's plan (roadmaps, composite steps, trajectories)
        planners::Solution solution;
        std::string solutionText;         // solution.json as validated
        planners::ValidationReport check; // the validator on solutionText read back
    };

    /** The solution of a solved plan of the problem at x, as solve() hands it out: the plan's
        trajectories and cost, x, seeds `run` (the problem's run seed) and `planner`, the metrics,
        `extra` with `problem` and, for a time objective, `objective` added. Not validated here. */
    planners::Solution solutionOf(const LatticeRoadmapProblem &problem, const LatticePlan &plan,
                                  std::span<const double> x, std::map<std::string, double> metrics,
                                  nlohmann::json extra);

    /** Runs the optimizer on the problem with the settings' budget and seed (set as the problem's run
        seed, hence the non-const problem). Throws PlanningError
        when the solution read back from its JSON fails the validator (a bug, never a user error). */
    SolveResult solve(LatticeRoadmapProblem &problem, const Optimizer &optimizer, const SolveSettings &settings);
} // namespace junction::problems
