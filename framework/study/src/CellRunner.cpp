#include "junction/framework/study/CellRunner.h"

#include "junction/framework/AtomicFile.h"
#include "junction/framework/CrashReport.h"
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
#include <sys/wait.h>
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
                    throw RunnerError("another junction process (study, compare or bench) is writing to '" + folder +
                                      "'; wait for it or use another folder");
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

        /** Checks each record line in file order against the job: `keep(line, cell)` for a record of a
            cell, `refuse(line, reason)` for a line that is unreadable, of no cell, made otherwise than
            the cell is defined now, or a second record of its cell. */
        template <class Keep, class Refuse>
        void checkRecords(const CellJob &job, const std::string &path, const std::vector<JsonLine> &lines, Keep keep,
                          Refuse refuse)
        {
            std::map<std::string, std::size_t> index;
            for (std::size_t i = 0; i < job.cells; ++i)
                if (!index.emplace(job.key(i), i).second)
                    throw RunnerError("cells " + describe(job, index[job.key(i)]) + " and " + describe(job, i) +
                                      " have the same key '" + job.key(i) + "'");
            std::vector<bool> done(job.cells, false);
            for (const JsonLine &line : lines)
            {
                const std::string where = path + ":" + std::to_string(line.number);
                std::string reason;
                try
                {
                    const std::string key = job.recordKey(line.text, where);
                    const auto it = index.find(key);
                    if (it == index.end())
                        reason = where + ": record " + key + " is not a cell of " + job.source;
                    else
                    {
                        if (job.checkRecord)
                            job.checkRecord(it->second, line.text, where);
                        if (done[it->second])
                            reason = where + ": record " + key + " appears twice";
                        else
                        {
                            done[it->second] = true;
                            keep(line, it->second);
                            continue;
                        }
                    }
                }
                catch (const std::exception &e)
                {
                    reason = e.what();
                }
                refuse(line, reason);
            }
        }

        /** Indices of the cells without a record; every record must be of a cell of the job. */
        std::vector<std::size_t> pendingCells(const CellJob &job, const std::string &path)
        {
            std::vector<bool> done(job.cells, false);
            const std::string advice = "; run it with another 'output' folder, or remove the folder to start over, "
                                       "or move the lines that do not fit aside with 'junction study --repair'";
            checkRecords(
                job, path, readJsonLines(path).lines, [&](const JsonLine &, std::size_t cell) { done[cell] = true; },
                [&](const JsonLine &, const std::string &reason) { throw RunnerError(reason + advice); });
            std::vector<std::size_t> pending;
            for (std::size_t i = 0; i < job.cells; ++i)
                if (!done[i])
                    pending.push_back(i);
            return pending;
        }
        /** The cell's failure when its process died (a signal or an exit without a record). */
        struct CellDied
        {
            std::string message;
        };

        /** Runs the cell in a child process (fork) and returns its record line; an exception in the
            child is rethrown here as a runtime_error, a death is CellDied. */
        std::string runIsolated(const CellJob &job, std::size_t cell, CellWorker &worker)
        {
            int fds[2];
            if (::pipe2(fds, O_CLOEXEC) != 0)
                throw RunnerError(std::string("cannot make a pipe: ") + std::strerror(errno));
            const pid_t pid = ::fork();
            if (pid < 0)
                throw RunnerError(std::string("cannot fork: ") + std::strerror(errno));
            if (pid == 0)
            {
                ::close(fds[0]);
                std::string out;
                try
                {
                    out = job.run(cell, worker);
                    out.insert(out.begin(), 'R'); // (not "R" + ...: GCC 12 warns of a false -Wrestrict)
                }
                catch (const std::exception &e)
                {
                    out = std::string("E") + e.what();
                }
                catch (...)
                {
                    out = "Ean unknown exception";
                }
                for (std::size_t done = 0; done < out.size();)
                {
                    const ssize_t n = ::write(fds[1], out.data() + done, out.size() - done);
                    if (n <= 0)
                        ::_exit(3);
                    done += static_cast<std::size_t>(n);
                }
                ::_exit(0); // no destructors or atexit handlers of the parent's objects
            }
            ::close(fds[1]);
            std::string in;
            char buffer[65536];
            for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;)
            {
                if (n < 0 && errno == EINTR)
                    continue;
                if (n < 0)
                    break;
                in.append(buffer, static_cast<std::size_t>(n));
            }
            ::close(fds[0]);
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
            {
            }
            if (WIFSIGNALED(status))
                throw CellDied{"signal " + std::to_string(WTERMSIG(status)) + " (" + signalName(WTERMSIG(status)) +
                               ") in " + describe(job, cell)};
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || in.empty())
                throw CellDied{"exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                               " without a record in " + describe(job, cell)};
            if (in[0] == 'E')
                throw std::runtime_error(in.substr(1));
            return in.substr(1);
        }
    } // namespace

    std::string failuresFilePath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "failures.jsonl").string();
    }

    std::string resultsFilePath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "results.jsonl").string();
    }

    std::string rejectedFilePath(const std::string &folder)
    {
        return (std::filesystem::path(folder) / "results.rejected.jsonl").string();
    }

    CellRunSummary rejectUnfitRecords(const std::string &folder, const CellJob &job)
    {
        const auto start = std::chrono::steady_clock::now();
        std::filesystem::create_directories(folder);
        const FolderLock lock(folder);
        CellRunSummary summary;
        summary.resultsPath = resultsFilePath(folder);
        const JsonLinesFile file = readJsonLines(summary.resultsPath);
        std::string kept, rejected;
        checkRecords(
            job, summary.resultsPath, file.lines, [&](const JsonLine &line, std::size_t) { kept += line.text + "\n"; },
            [&](const JsonLine &line, const std::string &reason)
            {
                rejected += line.text + "\n";
                summary.rejectedReasons.push_back(reason);
            });
        summary.rejected = summary.rejectedReasons.size();
        summary.repaired = file.truncatedTail; // a cut last line is dropped, as on resume
        summary.cells = job.cells;
        if (summary.rejected > 0)
        {
            // The rejected lines are safe on disk before the results lose them.
            for (std::size_t from = 0; from < rejected.size();)
            {
                const std::size_t end = rejected.find('\n', from);
                appendLineDurably(rejectedFilePath(folder), rejected.substr(from, end - from));
                from = end + 1;
            }
        }
        if (summary.rejected > 0 || summary.repaired)
            writeFileAtomically(summary.resultsPath, kept);
        summary.skipped = file.lines.size() - summary.rejected;
        summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return summary;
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
        std::atomic<bool> declined{false}; // mayStart said no once: no further cell starts
        std::mutex mutex;                  // guards the results file, cellsDone and failure
        std::condition_variable changed;
        std::size_t cellsDone = 0, workersLeft = 0, notStarted = 0;
        std::exception_ptr failure;
        std::string failedCell;

        auto worker = [&](std::size_t index)
        {
            CellWorker self(index, work);
            for (std::size_t i = next++; i < pending.size() && !stop; i = next++)
            {
                const std::size_t cell = pending[i];
                if (declined || (options.mayStart && !options.mayStart()))
                {
                    declined = true;
                    const std::lock_guard<std::mutex> guard(mutex);
                    ++notStarted;
                    continue; // counts every cell left, one by one
                }
                try
                {
                    self.startCell();
                    const CrashScope crash("running " + describe(job, cell)); // named if it dies
                    const std::string line = index >= options.jobs ? options.remote(index - options.jobs, cell)
                                             : options.isolate     ? runIsolated(job, cell, self)
                                                                   : job.run(cell, self);
                    const std::size_t expected = workOf(job, cell);
                    if (self.added() < expected) // a cell that stopped early counts as fully done
                        work += expected - self.added();
                    std::lock_guard<std::mutex> guard(mutex);
                    appendLineDurably(summary.resultsPath, line);
                    ++cellsDone;
                }
                catch (const CellDied &died)
                {
                    // Isolated: the cell is a recorded failure and the others go on.
                    work += workOf(job, cell) - std::min(workOf(job, cell), self.added());
                    std::lock_guard<std::mutex> guard(mutex);
                    auto quoted = [](const std::string &text)
                    {
                        std::string out = "\"";
                        for (char c : text)
                            out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
                        return out + "\"";
                    };
                    appendLineDurably(failuresFilePath(folder), "{\"cell\":" + quoted(job.key(cell)) +
                                                                    ",\"failure\":" + quoted(died.message) + "}");
                    summary.failures.push_back(died.message);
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
        summary.notStarted = notStarted;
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
        if (!summary.failures.empty())
        {
            std::string list;
            for (const std::string &f : summary.failures)
                list += "\n  " + f;
            throw RunnerError(std::to_string(summary.failures.size()) + " of " + std::to_string(pending.size()) +
                              " runs died (recorded in " + failuresFilePath(folder) + "; the " +
                              std::to_string(cellsDone) + " others are saved in " + summary.resultsPath +
                              " and a new start redoes only the dead ones):" + list);
        }
        return summary;
    }
} // namespace junction
