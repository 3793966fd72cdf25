#pragma once
// The comparison's runs as a CSV file and a short Markdown report: success rate, time to the first
// solution and cost by planner and scenario (number of robots). Only validated runs count as
// successes and enter the time and cost figures.

#include "junction/planners/Comparison.h"

#include <string>
#include <vector>

namespace junction::planners
{
    /** One line per run: scenario, robots, planner, run, status, solved, validated, time,
        first_solution_time, sum_path_length, makespan, waits, note, flowtime, delay, min_clearance
        (the time measures after the note, so that readers of the older columns keep working). */
    std::string comparisonCsv(const std::vector<RunRecord> &runs);

    struct ReportInfo
    {
        std::string command; // how the figures were made
        double wallSeconds = 0.0;
        double timeLimit = 0.0;
        unsigned int runs = 0;
        std::string machine; // e.g. the load average when it started
        /** Runs the comparison asks for; when the records hold fewer (a stop by --time-limit, Ctrl-C
            or a failure), the report says it is incomplete. 0: not known. */
        std::size_t cells = 0;
    };

    std::string comparisonMarkdown(const std::vector<RunRecord> &runs, const ReportInfo &info);

    /** Scenarios with at least one validated run: those that get a scatter picture. */
    std::vector<std::string> scatterScenarios(const std::vector<RunRecord> &runs);
    /** File name of a scenario's scatter picture: "scatter-<scenario>.svg". */
    std::string scatterFile(const std::string &scenario);
    /** SVG: sum of path lengths (x) against makespan (y) of the scenario's validated runs, one point
        per run, one colour per planner (the Pareto picture of length and time). */
    std::string comparisonScatter(const std::vector<RunRecord> &runs, const std::string &scenario);
} // namespace junction::planners
