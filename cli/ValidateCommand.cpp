// junction validate: re-checks a solution.json with the independent validator.

#include "Commands.h"
#include "junction/planners/scenario/Solution.h"

#include <iomanip>
#include <iostream>

namespace junction::cli
{
    namespace
    {
        /** An invalid solution is an error: main prints it on one line and exits with 1. */
        void run(const std::string &path)
        {
            const planners::Solution solution = planners::readSolution(path);
            const planners::ValidationReport report = planners::validateSolution(solution);
            if (!report.valid)
                throw std::runtime_error(path + ": invalid: " + report.reason);
            std::cout << std::setprecision(6) << path << ": valid: " << solution.robots.size() << " robots, cost "
                      << report.totalLength << ", makespan " << report.makespan << ", min clearance "
                      << report.minClearance << "\n";
        }
    } // namespace

    Command addValidateCommand(CLI::App &app, Context &)
    {
        auto *cmd =
            app.add_subcommand("validate", "Re-validate a solution.json (exit 0 valid, 1 invalid with the reason)");
        auto path = std::make_shared<std::string>();
        cmd->add_option("solution", *path, "the solution.json file")->required();
        return [cmd, path]
        {
            if (*cmd)
                run(*path);
        };
    }
} // namespace junction::cli
