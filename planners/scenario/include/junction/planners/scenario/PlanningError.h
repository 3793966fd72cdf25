#pragma once
// The error of the planning layers (scenario, lattice, planners, the lattice problem) for bad
// arguments and impossible requests; files have their own (ScenarioError, SolutionError).

#include <stdexcept>

namespace junction::planners
{
    /** Derives from std::invalid_argument: what callers caught before stays caught. */
    class PlanningError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };
} // namespace junction::planners
