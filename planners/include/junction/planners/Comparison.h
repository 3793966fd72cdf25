#pragma once
// Junction's planners against OMPL's on a list of scenarios, as a grid of cells (scenario, planner,
// run) for the one cell runner (runCells, junction/framework/study/CellRunner.h): each cell is one run
// of one planner in its own single-run ompl::tools::Benchmark on a fresh CentralizedProblem, its
// returned composite path is turned into per-robot trajectories and checked by the independent
// validator, and its record is one JSON line for <out>/results.jsonl. The planners layer does not
// include the study layer (docs/architecture.md), so the caller hands these cells to runCells
// (junction compare does, cli/CompareCommand.cpp); render() then writes the OMPL logs, runs.csv and
// report.md from every record. The logs get the extra per-run properties `sum path length REAL`,
// `makespan REAL`, `waits INTEGER`, `validated BOOLEAN` and `ompl seed INTEGER`.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/ComparisonError.h"
#include "junction/planners/ComparisonRecord.h"
#include "junction/planners/PlannerRegistry.h"

#include <cstddef>
#include <cstdint>
#include <mutex>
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

    struct ComparisonSummary
    {
        /** Every record, in cell order: scenarios and planners in the order given, runs in order. */
        std::vector<RunRecord> runs;
        std::string report; // report.md
        std::size_t cells = 0;
        std::size_t skipped = 0;    // already in the records when this run started
        std::size_t notStarted = 0; // left unrun by ComparisonRunOptions::timeLimit
    };

    /** Interval of OMPL's progress sampling, which times the first solutions of anytime planners. */
    constexpr double progressInterval = 0.05;

    /** OMPL's seed of a cell: OMPL's seed generator is set to it before the cell makes any OMPL object. */
    std::uint32_t omplCellSeed(std::uint64_t seed, const std::string &scenario, const std::string &planner,
                               unsigned int run);

    /** A scenario or planner name as a folder name: every character outside [A-Za-z0-9._+=-]
        written '_' (dRRT* -> dRRT_). */
    std::string comparisonFolderName(std::string name);
    /** Where a validated run's plan is written (solution.json format, docs/file-formats.md):
        <folder>/plans/<scenario>/<planner>/run-<run>/solution.json, both names as
        comparisonFolderName writes them. `junction view` shows them. */
    std::string comparisonPlanPath(const std::string &folder, const std::string &scenario, const std::string &planner,
                                   unsigned int run);

    /** The cells of a comparison into one folder. Every function but run() is meant for the runner's
        calling thread; run() may be called on several threads, one cell at a time each. */
    class ComparisonCells
    {
    public:
        /** Makes every planner spec once per scenario, so that a bad one fails here and the planners'
            names (the cells' keys) are known. Throws PlanningError for bad settings or specs. The
            registries must outlive the object. */
        ComparisonCells(std::vector<Scenario> scenarios, ComparisonSettings settings, const PlannerRegistry &planners,
                        const Registry<Optimizer> *optimizers, std::string folder);

        std::size_t size() const
        {
            return cells_.size();
        }
        /** The output folder: records, compare.json, logs, runs.csv, report.md. */
        const std::string &folder() const
        {
            return folder_;
        }
        const ComparisonSettings &settings() const
        {
            return settings_;
        }
        /** "scenario/planner/run". */
        const std::string &key(std::size_t cell) const
        {
            return keys_[cell];
        }
        /** "paper-1 dRRT* run 2/5". */
        std::string describe(std::size_t cell) const;
        /** The key of a record line; throws ComparisonError for an unreadable one. */
        static std::string recordKey(const std::string &line, const std::string &where);
        /** Throws ComparisonError when the record of the cell was made with another spec, time limit
            or seed. */
        void checkRecord(std::size_t cell, const std::string &line, const std::string &where);
        /** Checks <folder>/compare.json against the settings (checkContinues; records without one are
            refused), then writes it. Throws ComparisonError. */
        void ready();
        /** ready() succeeded: the folder's records are this comparison's. */
        bool isReady() const
        {
            return ready_;
        }
        /** Runs the cell and returns its record line (toJsonLine); a validated run's plan is written
            first (comparisonPlanPath), an unvalidated one's stale plan removed. */
        std::string run(std::size_t cell);
        /** The cell last started, for progress lines; empty before the first. */
        std::string current() const;
        /** Reads the records of `resultsPath` and writes <folder>/<scenario>.log, runs.csv and
            report.md (quoting `command` and `machine`) from them. */
        ComparisonSummary render(const std::string &resultsPath, const std::string &command,
                                 const std::string &machine) const;

    private:
        struct Cell
        {
            std::size_t scenario;
            std::size_t planner;
            unsigned int run;
        };
        RunRecord recordOf(const Cell &cell) const;

        std::vector<Scenario> scenarios_;
        ComparisonSettings settings_;
        const PlannerRegistry &planners_;
        const Registry<Optimizer> *optimizers_;
        std::string folder_;
        std::vector<std::vector<std::string>> names_; // per scenario, per spec
        std::vector<Cell> cells_;
        std::vector<std::string> keys_;
        std::size_t recordsSeen_ = 0;
        bool ready_ = false;
        mutable std::mutex currentMutex_;
        std::string current_;
    };

    struct ComparisonRunOptions
    {
        std::size_t jobs = 1;
        std::string command; // quoted by report.md
        std::string machine; // e.g. the load average at the start
        /** Seconds of wall time for the whole comparison, 0 for none: a run starts only when its own
            time limit ends before this one does (`compare --time-limit`). */
        double timeLimit = 0.0;
        /** About ten times a second: cells done (skipped included), all cells, the cell running. */
        std::function<void(std::size_t done, std::size_t total, const std::string &current)> progress;
    };

    /** Runs the cells missing from <folder>/results.jsonl on the one cell runner (CellRunner.h) and
        renders the log, runs.csv and report.md from the records. When a run fails, what was saved
        is rendered before the ComparisonError is thrown. */
    ComparisonSummary runComparison(ComparisonCells &cells, const ComparisonRunOptions &options);
} // namespace junction::planners
