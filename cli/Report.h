#pragma once
// The study report: Markdown (report.md) with SVG figures drawn by gnuplot, everything inside one
// folder with relative links, so the folder can be moved, committed or published as it is.

#include "Context.h"

#include <string>

namespace junction::cli
{
    struct ReportOptions
    {
        std::string results; // results folder (with results.jsonl and study.json) or a results file
        std::string out;     // report folder; empty means <results folder>/report
        double alpha = 0.05;
        std::string command; // the command line that made the report, quoted in it
    };

    /** Writes the report and returns the path of report.md. */
    std::string writeReport(const ReportOptions &options, const Context &context);
} // namespace junction::cli
