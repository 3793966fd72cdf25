#pragma once
// Runs every (problem, optimizer, run) cell of a study through the cell runner (CellRunner.h): each
// finished run is appended to <output>/results.jsonl and flushed to disk before its worker takes the
// next cell, so a study killed at any moment and started again skips what is done, loses no finished
// run and duplicates none. A cell's result depends only on the study and the cell, not on --jobs or
// order.

#include "junction/framework/study/CellRunner.h"
#include "junction/framework/study/Study.h"

#include <cstddef>
#include <functional>
#include <string>

namespace junction
{
    /** A study's progress: the cell runner's, a cell being a run and its work its evaluations. */
    using StudyProgress = CellProgress;

    struct StudyRunOptions
    {
        std::size_t jobs = 1; // worker threads
        std::string output;   // results folder; empty means the study's `output`
        /** Called on the calling thread about ten times a second, and once at the end. */
        std::function<void(const StudyProgress &)> progress;
        /** Runs the study's cells; empty means runCells on this process (MpiCells.h gives one over
            MPI ranks). */
        CellRunnerFunction runner;
        /** Each run in a child process (CellRunOptions::isolate): `junction study --isolate`. */
        bool isolate = false;
        /** Seconds of wall time per run (ObservedProblem::setTimeLimit), 0 for none: a run it ends
            is recorded with its best so far and `stopped` "time_limit". */
        double timeLimit = 0.0;
    };

    /** What a study run did: the cell runner's summary. */
    using StudySummary = CellRunSummary;

    /** <folder>/study.json beside resultsFilePath(folder): the study as run (problems, optimizer labels
        and full parameter values, runs, budget, seed); the report reads it. */
    std::string studyManifestPath(const std::string &folder);

    /** Runs the cells missing from the results file. Throws StudyError when the folder holds
        records of another study (other seed, budget, parameters or cells), when another process
        is running a study in the same folder, or when a run fails (finished runs stay saved). */
    StudySummary runStudy(const StudyDefinition &study, const Registry<Problem> &problems,
                          const Registry<Optimizer> &optimizers, const StudyRunOptions &options);
} // namespace junction
