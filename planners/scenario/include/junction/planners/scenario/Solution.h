#pragma once
// solution.json (format in docs/file-formats.md): the scenario with defaults filled, feasibility, cost, x,
// per-robot trajectories, seeds, metrics. Needs nlohmann_json on the include path of its users.

#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"
#include "junction/planners/scenario/Validator.h"

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace junction::planners
{
    /** A malformed solution file; the message names the file and the field. */
    class SolutionError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct Solution
    {
        Scenario scenario;
        bool feasible = false;
        double cost = 0.0;
        std::vector<double> x;
        std::vector<RobotTrajectory> robots;
        std::map<std::string, std::uint64_t> seeds;
        std::map<std::string, double> metrics;
        /** Further keys (optimizer, versions, ...), written and read back unchanged. */
        nlohmann::json extra = nlohmann::json::object();
    };

    nlohmann::json solutionToJson(const Solution &solution);
    /** `source` names the file in error messages. */
    Solution solutionFromJson(const nlohmann::json &json, const std::string &source);
    Solution readSolution(const std::string &path);

    /** What `junction validate` checks: the trajectories (validateTrajectories), that the file
        claims feasibility, and that its cost is the measured value of its objective (relative 1e-6): the key `objective`
        (name, w, free_flow) when present, else the sum of path lengths. */
    ValidationReport validateSolution(const Solution &solution, const ValidationSettings &settings = {});
} // namespace junction::planners
