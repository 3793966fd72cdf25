#pragma once
// Junction's planners against OMPL's on a list of scenarios, as a grid of cells (scenario, planner,
// run) run by the one cell runner (junction/framework/study/CellRunner.h): each cell is one run of
// one planner in its own single-run ompl::tools::Benchmark on a fresh CentralizedProblem, its
// returned composite path is turned into per-robot trajectories and checked by the independent
// validator, and its record is appended durably to <out>/results.jsonl. A comparison killed at any
// moment and started again with the same settings runs only the missing cells; the OMPL logs,
// runs.csv and report.md are rendered from the records at the end. The logs get the extra per-run
// properties `sum path length REAL`, `makespan REAL`, `waits INTEGER`, `validated BOOLEAN` and
// `ompl seed INTEGER`.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/ComparisonError.h"
#include "junction/planners/ComparisonRecord.h"
#include "junction/planners/PlannerRegistry.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace junction::planners
{
    struct ComparisonSettings
    {
        /** Planner specs (PlannerRegistry.h). */
        std::vector<std::string> planners;
        double timeLimit = 10.0; // seconds per run
        unsigned int runs = 5;
        double memoryLimit = 4096.0; // MB per run
        /** Let OMPL's PathSimplifier shorten every returned path (outside the time limit) before it
            is measured and validated. */
        bool simplify = false;
        /** Seeds the Junction planners' own streams, per planner and run, and OMPL's seed generator
            per cell. */
        std::uint64_t seed = 1;
        CentralizedSettings problem;
    };

    struct ComparisonProgress
    {
        std::size_t cellsTotal = 0;
        std::size_t cellsSkipped = 0; // already in the records at the start
        std::size_t cellsDone = 0;    // finished in this invocation
        std::string current;          // the cell last started, "paper-1 dRRT* run 2/5"
    };

    struct ComparisonRunOptions
    {
        /** Cells run at a time. Runs are limited by wall time, so more than one shares the cores
            between timed runs, and OMPL's seeding is then no longer reproducible. */
        std::size_t jobs = 1;
        /** Called on the calling thread about ten times a second, and once at the end. */
        std::function<void(const ComparisonProgress &)> progress;
        /** Quoted in report.md: how it was made, and the machine's state at the start. */
        std::string command;
        std::string machine;
    };

    struct ComparisonSummary
    {
        std::size_t cells = 0;
        std::size_t skipped = 0;
        std::size_t completed = 0;
        bool repaired = false; // a truncated last record was dropped before resuming
        /** Every record, in cell order: scenarios and planners in the order given, runs in order. */
        std::vector<RunRecord> runs;
        std::string report; // report.md
    };

    /** Interval of OMPL's progress sampling, which times the first solutions of anytime planners. */
    constexpr double progressInterval = 0.05;

    /** OMPL's seed of a cell: OMPL's seed generator is set to it before the cell makes any OMPL object. */
    std::uint32_t omplCellSeed(std::uint64_t seed, const std::string &scenario, const std::string &planner,
                               unsigned int run);

    /** Runs every planner of the settings `runs` times on every scenario into `folder`, skipping the
        cells whose record is already there, then writes <folder>/<scenario>.log, runs.csv and
        report.md from all records. `optimizers` is needed by optimizer planners.
        Throws PlanningError for bad settings or planner specs before anything runs, and
        ComparisonError when the folder holds another comparison (compare.json), another process
        writes to it, or a run fails (the finished runs stay saved and are rendered). */
    ComparisonSummary runComparison(const std::vector<Scenario> &scenarios, const ComparisonSettings &settings,
                                    const PlannerRegistry &planners, const Registry<Optimizer> *optimizers,
                                    const std::string &folder, const ComparisonRunOptions &options = {});
} // namespace junction::planners
