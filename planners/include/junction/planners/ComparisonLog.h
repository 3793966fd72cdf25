#pragma once
// The OMPL benchmark log of one scenario, written back from the records of its runs: every run was
// one single-run ompl::tools::Benchmark, and this file joins them into the log one Benchmark over
// all planners and runs would have written (Benchmark::saveResultsToStream), which
// ompl_benchmark_statistics loads as one experiment.

#include "junction/planners/ComparisonRecord.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace junction::planners
{
    struct LogExperiment
    {
        std::string name; // the scenario
        /** Experiment properties, "robots INTEGER" -> "4", ... */
        std::map<std::string, std::string> parameters;
        double maxTime = 0.0;
        double maxMemory = 0.0;
        unsigned int runCount = 0;
        std::uint32_t seed = 0;
    };

    /** The log of `runs`: planners in order of first appearance, each planner's runs in the order
        given. The start is the earliest run's, the duration the sum of the runs', host, CPU and
        setup those of the first run, with every planner's properties. Empty without runs. */
    std::string benchmarkLog(const LogExperiment &experiment, const std::vector<const RunRecord *> &runs);
} // namespace junction::planners
