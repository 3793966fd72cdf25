#include "Commands.h"
#include "junction/framework/study/Report.h"
#include "junction/problems/lattice/LatticeReport.h"

#include <iostream>

namespace junction::cli
{
    Command addReportCommand(CLI::App &app, Context &context)
    {
        auto *cmd = app.add_subcommand(
            "report", "Write a study report: statistics tables and SVG charts in Markdown (see docs/studies.md)");
        auto o = std::make_shared<ReportOptions>();
        cmd->add_option("results", o->results, "results folder of `junction study` (or its results.jsonl)")
            ->required()
            ->check(CLI::ExistingPath);
        cmd->add_option("-o,--out", o->out, "report folder (default: <results folder>/report)");
        cmd->add_option("--alpha", o->alpha, "significance level of the pairwise tests")
            ->capture_default_str()
            ->check(CLI::Range(1e-6, 0.5));
        cmd->add_option("--measure", o->measure,
                        "rank by this metric of each run's best evaluation (e.g. makespan, flowtime, delay, "
                        "sum_length) instead of the cost");
        return [cmd, o, &context]
        {
            if (!*cmd)
                return;
            o->command = "junction report " + o->results + (o->out.empty() ? "" : " --out " + o->out);
            if (o->alpha != 0.05)
                o->command += " --alpha " + std::to_string(o->alpha);
            if (!o->measure.empty())
                o->command += " --measure " + o->measure;
            o->problemSection = [&context](const std::string &folder, const ResultsSet &results, std::size_t problem)
            { return problems::latticeFigures(folder, results, problem, context.problems); };
            std::cout << "report: " << writeReport(*o) << "\n";
        };
    }
} // namespace junction::cli
