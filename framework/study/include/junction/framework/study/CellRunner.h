#pragma once
// The one experiment runner: a grid of independent cells, one JSON record per finished cell
// appended to <folder>/results.jsonl and flushed to disk before its worker takes the next cell, so
// that a run killed at any moment and started again skips what is done (by cell key), loses no
// finished cell and duplicates none. It knows nothing of optimizers or planners: the optimizer study
// (StudyRunner.h) is one client, and any (scenario, planner, run) grid can be another.

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace junction
{
    /** A refused folder (records of other cells, a second writer) or a failed cell. */
    class RunnerError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct CellProgress
    {
        std::size_t cellsTotal = 0;
        std::size_t cellsSkipped = 0; // already in the results file at the start
        std::size_t cellsDone = 0;    // finished in this invocation
        std::size_t workTotal = 0;    // of the cells to do in this invocation, in the job's units
        std::size_t workDone = 0;
    };

    /** What a running cell sees of its thread. */
    class CellWorker
    {
    public:
        CellWorker(std::size_t index, std::atomic<std::size_t> &work)
          : index_(index)
          , work_(work)
        {
        }
        /** 0 .. jobs-1: per-thread state (problem instances, planners) is indexed by it. */
        std::size_t index() const
        {
            return index_;
        }
        /** Reports progress in the job's work units; safe to call from the cell's thread at any rate. */
        void addWork(std::size_t units)
        {
            work_ += units;
            added_ += units;
        }
        std::size_t added() const
        {
            return added_;
        }
        void startCell()
        {
            added_ = 0;
        }

    private:
        std::size_t index_;
        std::atomic<std::size_t> &work_;
        std::size_t added_ = 0;
    };

    /** A client's grid. Every function but `run` is called on the calling thread. */
    struct CellJob
    {
        std::size_t cells = 0;
        /** Stable, unique key of cell i: how a record in the file is matched to its cell. */
        std::function<std::string(std::size_t cell)> key;
        /** Optional: cell i in messages ("problem 'sphere', optimizer 'rades', run 3"); default its key. */
        std::function<std::string(std::size_t cell)> describe;
        /** The key of a record line already in the file; throws to refuse an unreadable line. */
        std::function<std::string(const std::string &line, const std::string &where)> recordKey;
        /** Optional: throws RunnerError when the record of cell i was made otherwise than the cell is
            defined now (another seed, budget or parameters). */
        std::function<void(std::size_t cell, const std::string &line, const std::string &where)> checkRecord;
        /** Optional: work units of cell i for progress (e.g. its evaluation budget); default 1. */
        std::function<std::size_t(std::size_t cell)> work;
        /** Runs cell i and returns its record as one line of JSON. Called on worker threads, one
            cell at a time per worker; must depend on the cell only, not on the worker or the order. */
        std::function<std::string(std::size_t cell, CellWorker &worker)> run;
        /** Optional: called once the file is known to hold only cells of this job, before any cell
            runs (writes a manifest beside the records). */
        std::function<void()> ready;
        /** What the cells belong to, in messages ("is not a cell of <source>"). */
        std::string source;
    };

    struct CellRunOptions
    {
        std::size_t jobs = 1; // worker threads
        /** Runs each cell in a child process (fork): a cell whose process dies by a signal is recorded
            in <folder>/failures.jsonl ("signal 11 (Segmentation fault) in ..."), the other cells go
            on, and runCells throws at the end listing the dead ones. The cell code must not rely on
            other threads' locks (the child holds only its own thread). */
        bool isolate = false;
        /** Called on the calling thread about ten times a second, and once at the end. */
        std::function<void(const CellProgress &)> progress;
        /** Workers beyond `jobs` whose cells run elsewhere (on other MPI ranks, MpiCells.h):
            `remote(w, cell)` returns the record line of cell `cell` run by remote worker w in
            0 .. remoteWorkers-1, or throws. Their records are written here like the local ones. */
        std::size_t remoteWorkers = 0;
        std::function<std::string(std::size_t worker, std::size_t cell)> remote;
        /** Optional, called on worker threads: asked before a cell starts; false leaves that cell and
            the later ones unrun (a clean early stop, `compare --time-limit`; a new start runs them). */
        std::function<bool()> mayStart;
    };

    struct CellRunSummary
    {
        std::string resultsPath;
        std::size_t cells = 0;
        std::size_t skipped = 0;
        std::size_t completed = 0;
        bool repaired = false; // a truncated last line was dropped before resuming
        /** Lines moved to results.rejected.jsonl by rejectUnfitRecords, with why each was. */
        std::size_t rejected = 0;
        std::vector<std::string> rejectedReasons;
        /** Cells whose isolated process died, one message each. */
        std::vector<std::string> failures;
        /** Cells left unrun because mayStart said no. */
        std::size_t notStarted = 0;
        double seconds = 0.0;
    };

    /** How a client's cells are run: runCells, or a distributed runner (MpiCells.h) with its signature. */
    using CellRunnerFunction =
        std::function<CellRunSummary(const std::string &folder, const CellJob &job, const CellRunOptions &options)>;

    /** <folder>/failures.jsonl: one line per isolated cell whose process died. */
    std::string failuresFilePath(const std::string &folder);

    /** <folder>/results.rejected.jsonl: where rejectUnfitRecords moves the lines that do not fit. */
    std::string rejectedFilePath(const std::string &folder);

    /** The way forward from a damaged results file (`junction study --repair`): moves every line
        runCells would refuse (unreadable, of no cell, made otherwise than its cell is defined now, a
        second record of a cell) to the end of <folder>/results.rejected.jsonl, then rewrites
        results.jsonl atomically with the other lines in their order (a cut last line is dropped).
        Runs no cell. `rejected` counts the moved lines; `skipped` the kept ones. */
    CellRunSummary rejectUnfitRecords(const std::string &folder, const CellJob &job);

    /** <folder>/results.jsonl. */
    std::string resultsFilePath(const std::string &folder);

    /** Runs the cells whose key is not in <folder>/results.jsonl, cells in index order. Throws
        RunnerError when the file holds a record of no cell or one cell twice, when another process
        runs cells in the same folder, or when a cell fails (the finished ones stay saved). */
    CellRunSummary runCells(const std::string &folder, const CellJob &job, const CellRunOptions &options);

    /** CPU time of the calling thread: unlike wall time, it leaves out waits for other jobs and the
        machine's load. */
    double threadCpuSeconds();
} // namespace junction
