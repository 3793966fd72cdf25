#include "junction/framework/study/StudyRunner.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/Results.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <sys/file.h>
#include <thread>
#include <tuple>
#include <unistd.h>

namespace junction
{
    namespace
    {
        using CellKey = std::tuple<std::string, std::string, std::size_t>; // problem, optimizer label, run

        /** An exclusive lock on <folder>/.lock for the lifetime of the object; the kernel drops it
            when the process dies, so a killed study never leaves a stale lock. */
        class FolderLock
        {
        public:
            explicit FolderLock(const std::string &folder)
            {
                const std::string path = folder + "/.lock";
                fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
                if (fd_ < 0)
                    throw StudyError("cannot open '" + path + "': " + std::strerror(errno));
                if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
                {
                    ::close(fd_);
                    throw StudyError("another junction study is writing to '" + folder + "'");
                }
            }
            ~FolderLock()
            {
                ::close(fd_);
            }
            FolderLock(const FolderLock &) = delete;
            FolderLock &operator=(const FolderLock &) = delete;

        private:
            int fd_ = -1;
        };

        std::string describe(const StudyDefinition &study, const StudyCell &cell)
        {
            return "problem '" + study.problems[cell.problem].key + "', optimizer '" +
                   study.optimizers[cell.optimizer].label + "', run " + std::to_string(cell.run);
        }

        /** Indices of the cells not in the file; every record must be a cell of this study as defined now. */
        std::vector<std::size_t> pendingCells(const StudyDefinition &study, const std::vector<StudyCell> &cells,
                                              const std::vector<std::string> &canonical,
                                              const std::vector<RunRecord> &records, const std::string &path)
        {
            std::map<CellKey, std::size_t> index;
            for (std::size_t i = 0; i < cells.size(); ++i)
                index[{study.problems[cells[i].problem].key, study.optimizers[cells[i].optimizer].label,
                       cells[i].run}] = i;
            std::vector<bool> done(cells.size(), false);
            const std::string advice = "; run it with another 'output' folder, or remove the folder to start over";
            for (const auto &r : records)
            {
                const std::string what = "record (problem '" + r.problem + "', optimizer '" + r.optimizer + "', run " +
                                         std::to_string(r.run) + ")";
                const auto it = index.find({r.problem, r.optimizer, r.run});
                if (it == index.end())
                    throw StudyError(path + ": " + what + " is not a cell of " + study.source + advice);
                const StudyCell &cell = cells[it->second];
                if (r.spec != canonical[cell.optimizer])
                    throw StudyError(path + ": " + what + " was made with '" + r.spec + "', the study now gives '" +
                                     canonical[cell.optimizer] + "'" + advice);
                if (r.seed != cell.seed || r.problemSeed != cell.problemSeed || r.budget != study.budget)
                    throw StudyError(path + ": " + what + " was made with another seed or budget" + advice);
                if (done[it->second])
                    throw StudyError(path + ": " + what + " appears twice");
                done[it->second] = true;
            }
            std::vector<std::size_t> pending;
            for (std::size_t i = 0; i < cells.size(); ++i)
                if (!done[i])
                    pending.push_back(i);
            return pending;
        }

        StudyManifest manifestOf(const StudyDefinition &study, const std::vector<std::string> &canonical)
        {
            StudyManifest m;
            m.name = study.name;
            m.description = study.description;
            m.source = study.source;
            for (const auto &p : study.problems)
                m.problems.push_back(p.key);
            for (std::size_t i = 0; i < study.optimizers.size(); ++i)
                m.optimizers.push_back({study.optimizers[i].label, toString(study.optimizers[i].spec), canonical[i]});
            m.runs = study.runs;
            m.budget = study.budget;
            m.seed = study.seed;
            return m;
        }

        RunRecord recordOf(const StudyDefinition &study, const StudyCell &cell, const std::string &canonical,
                           const ObservedProblem &observed)
        {
            RunRecord r;
            r.problem = study.problems[cell.problem].key;
            r.optimizer = study.optimizers[cell.optimizer].label;
            r.spec = canonical;
            r.run = cell.run;
            r.seed = cell.seed;
            r.problemSeed = cell.problemSeed;
            r.budget = study.budget;
            r.evaluations = observed.evaluations();
            r.bestCost = observed.hasBest() ? observed.bestCost() : std::numeric_limits<double>::infinity();
            r.feasible = observed.hasBest() && observed.best().feasible;
            r.bestX = observed.bestX();
            r.wallTime = observed.elapsedSeconds();
            r.metrics = observed.hasBest() ? observed.best().metrics : std::map<std::string, double>{};
            r.improvements = RunRecord::compress(observed.trace());
            return r;
        }
    } // namespace

    std::string resultsFilePath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "results.jsonl").string();
    }

    std::string studyManifestPath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "study.json").string();
    }

    StudySummary runStudy(const StudyDefinition &study, const Registry<Problem> &problems,
                          const Registry<Optimizer> &optimizers, const StudyRunOptions &options)
    {
        const auto start = std::chrono::steady_clock::now();
        validateStudy(study, problems, optimizers);
        const std::string folder = options.output.empty() ? study.output : options.output;
        std::filesystem::create_directories(folder);
        const FolderLock lock(folder);

        std::vector<std::string> canonical;
        std::vector<OptimizerPtr> optimizerObjects; // minimize() is const and thread-safe: one per entry
        for (const auto &o : study.optimizers)
        {
            canonical.push_back(canonicalSpec(optimizers, o.spec));
            optimizerObjects.push_back(optimizers.create(o.spec));
        }

        StudySummary summary;
        summary.resultsPath = resultsFilePath(folder);
        summary.repaired = repairResults(summary.resultsPath);
        const std::vector<StudyCell> cells = studyCells(study);
        const std::vector<std::size_t> pending =
            pendingCells(study, cells, canonical, readResults(summary.resultsPath).records, summary.resultsPath);
        writeFileAtomically(studyManifestPath(folder), toJson(manifestOf(study, canonical)));
        summary.cells = cells.size();
        summary.skipped = cells.size() - pending.size();

        std::atomic<std::size_t> next{0}, evaluations{0};
        std::atomic<bool> stop{false};
        std::mutex mutex; // guards the results file, runsDone and failure
        std::condition_variable changed;
        std::size_t runsDone = 0, workersLeft = 0;
        std::exception_ptr failure;
        std::string failedCell;

        auto worker = [&]
        {
            // Problem::setRunSeed changes an instance, so every worker has its own instances (this also
            // meets ThreadSafety::None and Basic); created on first use, reused across runs.
            std::map<std::size_t, ProblemPtr> instances;
            for (std::size_t i = next++; i < pending.size() && !stop; i = next++)
            {
                const StudyCell &cell = cells[pending[i]];
                try
                {
                    auto &problem = instances[cell.problem];
                    if (!problem)
                        problem = problems.create(study.problems[cell.problem].spec);
                    problem->setRunSeed(cell.problemSeed);
                    ObservedProblem observed(*problem, study.budget);
                    observed.setListener([&](const ObservedProblem &) { ++evaluations; });
                    Rng rng(cell.seed);
                    optimizerObjects[cell.optimizer]->minimize(observed, rng);
                    const std::string line = toJsonLine(recordOf(study, cell, canonical[cell.optimizer], observed));
                    evaluations += study.budget - observed.evaluations(); // an optimizer that stopped early
                    std::lock_guard<std::mutex> guard(mutex);
                    appendLineDurably(summary.resultsPath, line);
                    ++runsDone;
                }
                catch (...)
                {
                    std::lock_guard<std::mutex> guard(mutex);
                    if (!failure)
                    {
                        failure = std::current_exception();
                        failedCell = describe(study, cell);
                    }
                    stop = true;
                }
                changed.notify_all();
            }
            std::lock_guard<std::mutex> guard(mutex);
            --workersLeft;
            changed.notify_all();
        };

        const std::size_t jobs = std::max<std::size_t>(1, std::min(options.jobs, pending.size()));
        std::vector<std::thread> threads;
        workersLeft = pending.empty() ? 0 : jobs;
        for (std::size_t j = 0; j < workersLeft; ++j)
            threads.emplace_back(worker);

        auto report = [&](std::size_t done)
        {
            if (options.progress)
                options.progress({cells.size(), summary.skipped, done, pending.size() * study.budget,
                                  std::min(evaluations.load(), pending.size() * study.budget)});
        };
        {
            std::unique_lock<std::mutex> guard(mutex);
            while (workersLeft > 0)
            {
                changed.wait_for(guard, std::chrono::milliseconds(100));
                const std::size_t done = runsDone;
                guard.unlock();
                report(done);
                guard.lock();
            }
        }
        for (auto &t : threads)
            t.join();
        report(runsDone);

        summary.completed = runsDone;
        summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (failure)
            try
            {
                std::rethrow_exception(failure);
            }
            catch (const std::exception &e)
            {
                throw StudyError(failedCell + " failed: " + e.what() + " (" + std::to_string(runsDone) +
                                 " runs of this invocation are saved in " + summary.resultsPath + ")");
            }
        return summary;
    }
} // namespace junction
