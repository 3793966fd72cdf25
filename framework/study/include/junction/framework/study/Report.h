#pragma once
// The study report: Markdown (report.md) with SVG figures drawn by gnuplot, everything inside one
// folder with relative links, so the folder can be moved, committed or published as it is.

#include "junction/framework/study/ResultsAnalysis.h"

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace junction
{
    /** A report that cannot be made: no finished runs, no gnuplot. */
    class ReportError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** Extra Markdown at the end of problem p's section, given the report folder to write figures
        into: how a caller adds pictures the study library cannot draw (planning problems). */
    using ReportProblemSection =
        std::function<std::string(const std::string &folder, const ResultsSet &results, std::size_t problem)>;

    struct ReportOptions
    {
        std::string results; // results folder (with results.jsonl and study.json) or a results file
        std::string out;     // report folder; empty means <results folder>/report
        double alpha = 0.05;
        std::string command;                 // the command line that made the report, quoted in it
        /** Rank by this metric of each run's best evaluation instead of its cost (e.g. makespan;
            smaller is better; a run whose best point is infeasible ranks last); empty: the cost. */
        std::string measure;
        ReportProblemSection problemSection; // optional
    };

    /** Writes the report and returns the path of report.md. */
    std::string writeReport(const ReportOptions &options);
} // namespace junction
