#pragma once
// One run of `junction compare` as it is stored: the figures of runs.csv, the seeds it was made with,
// and the run's part of its OMPL benchmark log, so that the log, runs.csv and report.md can all be
// rendered from the records file (ComparisonLog.h, ComparisonReport.h). One record is one JSON line
// of <out>/results.jsonl (docs/file-formats.md#junction-compare-outputs).

#include "junction/planners/ComparisonError.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace junction::planners
{
    /** What one single-run ompl::tools::Benchmark recorded, enough to write it back into a log. */
    struct BenchmarkRun
    {
        using Properties = std::map<std::string, std::string>;
        /** The run's properties ("time REAL" -> "0.5", ...), Junction's included. */
        Properties properties;
        /** The planner's parameters, the log's "common properties". */
        Properties common;
        /** Names of the planner's progress properties, and one sample of them per progress interval. */
        std::vector<std::string> progressNames;
        std::vector<Properties> progress;
        /** The experiment around the run: host, CPU, SimpleSetup::print, start (microseconds since the
            epoch, system clock) and seconds the benchmark took. */
        std::string host;
        std::string cpuInfo;
        std::string setupInfo;
        std::int64_t started = 0;
        double duration = 0.0;
    };

    /** One run of one planner on one scenario. */
    struct RunRecord
    {
        std::string scenario;
        std::size_t robots = 0;
        std::string planner; // its name: the cell's planner key
        std::string spec;    // the planner spec as given in --planners
        unsigned int run = 0;
        std::uint64_t seed = 0;     // the Junction planner's stream (seedPlanner)
        std::uint32_t omplSeed = 0; // OMPL's seed generator, set before the run's objects were made
        double timeLimit = 0.0;     // seconds
        std::string status;         // OMPL's PlannerStatus name
        bool solved = false;        // OMPL: an exact solution was returned
        bool validated = false;     // the validator accepted it (a run counts as a success only then)
        double time = 0.0;          // seconds the planner ran
        /** Seconds to the first solution: from the progress series of anytime planners (sampled every
            progressInterval seconds), else the run time; NaN without a solution. */
        double firstSolution = 0.0;
        double sumLength = 0.0;    // NaN unless validated
        double makespan = 0.0;     // NaN unless validated
        double flowtime = 0.0;     // NaN unless validated (and in records written before it existed)
        double delay = 0.0;        // NaN unless validated
        double minClearance = 0.0; // NaN unless validated; +inf when no two robots came near
        std::size_t waits = 0;
        /** The validator's reason for rejecting, or the planner's failure message. */
        std::string note;
        /** Seconds the whole cell took: problem, planner, benchmark and validation. */
        double wallTime = 0.0;
        /** Peak resident memory (MB) of the process while the cell ran (PeakMemory.h; with several
            jobs, of all the cells running then); NaN where unknown and in older records. */
        double peakMemory = 0.0;
        BenchmarkRun ompl;
    };

    /** The cell key of a run: "scenario/planner/run". */
    std::string runKey(const std::string &scenario, const std::string &planner, unsigned int run);

    /** One line of JSON without a newline, with "kind": "compare"; NaN is written as null. */
    std::string toJsonLine(const RunRecord &record);
    /** Parses a line written by toJsonLine; `where` (file:line) prefixes the ComparisonError. */
    RunRecord runRecordFromJson(const std::string &line, const std::string &where);
} // namespace junction::planners
