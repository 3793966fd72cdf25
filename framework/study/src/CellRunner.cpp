#include "junction/framework/study/CellRunner.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/study/JsonLines.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <ctime>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <mutex>
#include <sys/file.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace junction
{
    namespace
    {
        /** An exclusive lock on <folder>/.lock for the lifetime of the object; the kernel drops it
            when the process dies, so a killed run never leaves a stale lock. */
        class FolderLock
        {
        public:
            explicit FolderLock(const std::string &folder)
            {
                const std::string path = folder + "/.lock";
                fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
                if (fd_ < 0)
                    throw RunnerError("cannot open '" + path + "': " + std::strerror(errno));
                if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
                {
                    ::close(fd_);
                    throw RunnerError("another junction study is writing to '" + folder + "'");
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

        std::string describe(const CellJob &job, std::size_t cell)
        {
            return job.describe ? job.describe(cell) : job.key(cell);
        }

        std::size_t workOf(const CellJob &job, std::size_t cell)
        {
            return job.work ? job.work(cell) : 1;
        }

        /** Indices of the cells without a record; every record must be of a cell of the job. */
        std::vector<std::size_t> pendingCells(const CellJob &job, const std::string &path)
        {
            std::map<std::string, std::size_t> index;
            for (std::size_t i = 0; i < job.cells; ++i)
                if (!index.emplace(job.key(i), i).second)
                    throw RunnerError("cells " + describe(job, index[job.key(i)]) + " and " + describe(job, i) +
                                      " have the same key '" + job.key(i) + "'");
            std::vector<bool> done(job.cells, false);
            const std::string advice = "; run it with another 'output' folder, or remove the folder to start over";
            for (const JsonLine &line : readJsonLines(path).lines)
            {
                const std::string where = path + ":" + std::to_string(line.number);
                const std::string key = job.recordKey(line.text, where);
                const auto it = index.find(key);
                if (it == index.end())
                    throw RunnerError(where + ": record " + key + " is not a cell of " + job.source + advice);
                if (job.checkRecord)
                    job.checkRecord(it->second, line.text, where);
                if (done[it->second])
                    throw RunnerError(where + ": record " + key + " appears twice");
                done[it->second] = true;
            }
            std::vector<std::size_t> pending;
            for (std::size_t i = 0; i < job.cells; ++i)
                if (!done[i])
                    pending.push_back(i);
            return pending;
        }
    } // namespace

    std::string resultsFilePath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "results.jsonl").string();
    }

    double threadCpuSeconds()
    {
        timespec t{};
        ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    }

    CellRunSummary runCells(const std::string &folder, const CellJob &job, const CellRunOptions &options)
    {
        const auto start = std::chrono::steady_clock::now();
        std::filesystem::create_directories(folder);
        const FolderLock lock(folder);

        CellRunSummary summary;
        summary.resultsPath = resultsFilePath(folder);
        summary.repaired = repairJsonLines(summary.resultsPath);
        const std::vector<std::size_t> pending = pendingCells(job, summary.resultsPath);
        if (job.ready)
            job.ready();
        summary.cells = job.cells;
        summary.skipped = job.cells - pending.size();
        std::size_t workTotal = 0;
        for (std::size_t i : pending)
            workTotal += workOf(job, i);

        std::atomic<std::size_t> next{0}, work{0};
        std::atomic<bool> stop{false};
        std::mutex mutex; // guards the results file, cellsDone and failure
        std::condition_variable changed;
        std::size_t cellsDone = 0, workersLeft = 0;
        std::exception_ptr failure;
        std::string failedCell;

        auto worker = [&](std::size_t index)
        {
            CellWorker self(index, work);
            for (std::size_t i = next++; i < pending.size() && !stop; i = next++)
            {
                const std::size_t cell = pending[i];
                try
                {
                    self.startCell();
                    const std::string line =
                        index < options.jobs ? job.run(cell, self) : options.remote(index - options.jobs, cell);
                    const std::size_t expected = workOf(job, cell);
                    if (self.added() < expected) // a cell that stopped early counts as fully done
                        work += expected - self.added();
                    std::lock_guard<std::mutex> guard(mutex);
                    appendLineDurably(summary.resultsPath, line);
                    ++cellsDone;
                }
                catch (...)
                {
                    std::lock_guard<std::mutex> guard(mutex);
                    if (!failure)
                    {
                        failure = std::current_exception();
                        failedCell = describe(job, cell);
                    }
                    stop = true;
                }
                changed.notify_all();
            }
            std::lock_guard<std::mutex> guard(mutex);
            --workersLeft;
            changed.notify_all();
        };

        const std::size_t remote = options.remote ? options.remoteWorkers : 0;
        const std::size_t jobs = std::max<std::size_t>(1, std::min(options.jobs + remote, pending.size()));
        std::vector<std::thread> threads;
        workersLeft = pending.empty() ? 0 : jobs;
        for (std::size_t j = 0; j < workersLeft; ++j)
            threads.emplace_back(worker, j);

        auto report = [&](std::size_t done)
        {
            if (options.progress)
                options.progress({job.cells, summary.skipped, done, workTotal, std::min(work.load(), workTotal)});
        };
        {
            std::unique_lock<std::mutex> guard(mutex);
            while (workersLeft > 0)
            {
                changed.wait_for(guard, std::chrono::milliseconds(100));
                const std::size_t done = cellsDone;
                guard.unlock();
                report(done);
                guard.lock();
            }
        }
        for (auto &t : threads)
            t.join();
        report(cellsDone);

        summary.completed = cellsDone;
        summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (failure)
            try
            {
                std::rethrow_exception(failure);
            }
            catch (const std::exception &e)
            {
                throw RunnerError(failedCell + " failed: " + e.what() + " (" + std::to_string(cellsDone) +
                                  " runs of this invocation are saved in " + summary.resultsPath + ")");
            }
        return summary;
    }
} // namespace junction
