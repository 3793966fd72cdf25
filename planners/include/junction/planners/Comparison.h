#pragma once
// Junction's planners against OMPL's on one scenario, in one ompl::tools::Benchmark: every planner
// gets the same CentralizedProblem, and after every run the returned composite path is turned into
// per-robot trajectories and checked by the independent validator. The OMPL benchmark log gets
// the extra per-run properties `sum path length REAL`, `makespan REAL`, `waits INTEGER` and
// `validated BOOLEAN`.

#include "junction/framework/Optimizer.h"
#include "junction/framework/Registry.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PlannerRegistry.h"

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
        /** Seeds the Junction planners' own streams, per planner and run. */
        std::uint64_t seed = 1;
        CentralizedSettings problem;
    };

    /** One run of one planner. */
    struct RunRecord
    {
        std::string scenario;
        std::size_t robots = 0;
        std::string planner;
        unsigned int run = 0;
        std::string status;     // OMPL's PlannerStatus name
        bool solved = false;    // OMPL: an exact solution was returned
        bool validated = false; // the validator accepted it (a run counts as a success only then)
        double time = 0.0;      // seconds the planner ran
        /** Seconds to the first solution: from the progress series of anytime planners (sampled every
            progressInterval seconds), else the run time; NaN without a solution. */
        double firstSolution = 0.0;
        double sumLength = 0.0;
        double makespan = 0.0;
        std::size_t waits = 0;
        /** The validator's reason for rejecting, or the planner's failure message. */
        std::string note;
    };

    struct ComparisonResult
    {
        std::string scenario;
        std::size_t robots = 0;
        /** The OMPL benchmark log, for ompl_benchmark_statistics. */
        std::string log;
        std::vector<RunRecord> runs;
        double seconds = 0.0; // wall time of the benchmark
    };

    /** Called before every run: planner name, its run index (from 0), and runs done so far of all. */
    using ComparisonProgress =
        std::function<void(const std::string &planner, unsigned int run, std::size_t done, std::size_t total)>;

    /** Interval of OMPL's progress sampling, which times the first solutions of anytime planners. */
    constexpr double progressInterval = 0.05;

    /** Runs every planner of `planners` named in the settings `runs` times on the scenario; `optimizers` is
        needed by optimizer planners.
        Throws PlanningError for bad planner specs before anything runs. */
    ComparisonResult runComparison(const Scenario &scenario, const ComparisonSettings &settings,
                                   const PlannerRegistry &planners, const Registry<Optimizer> *optimizers,
                                   const ComparisonProgress &progress = {});
} // namespace junction::planners
