// Rank 0 hands out cells and writes records; the other ranks run cells. MPI calls are serialized by
// one mutex per process (MPI_THREAD_SERIALIZED is enough and widely provided) and every wait polls
// with a short sleep, because OpenMPI's blocking calls spin and would take a core from the workers
// on an oversubscribed machine.

#include "junction/framework/study/mpi/MpiCells.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mpi.h>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace junction::mpi
{
    namespace
    {
        constexpr std::uint64_t stopCell = std::numeric_limits<std::uint64_t>::max();
        constexpr auto pollInterval = std::chrono::milliseconds(1);

        std::mutex &mpiMutex()
        {
            static std::mutex m;
            return m;
        }

        void sendPolling(const void *data, int count, MPI_Datatype type, int dest, int tag)
        {
            MPI_Request request;
            {
                std::lock_guard<std::mutex> guard(mpiMutex());
                MPI_Isend(data, count, type, dest, tag, MPI_COMM_WORLD, &request);
            }
            for (int done = 0;;)
            {
                {
                    std::lock_guard<std::mutex> guard(mpiMutex());
                    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
                }
                if (done)
                    return;
                std::this_thread::sleep_for(pollInterval);
            }
        }

        /** The next message from `source` with `tag`, as bytes. */
        std::string receivePolling(int source, int tag)
        {
            for (;;)
            {
                {
                    std::lock_guard<std::mutex> guard(mpiMutex());
                    int flag = 0;
                    MPI_Status status;
                    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
                    if (flag)
                    {
                        int count = 0;
                        MPI_Get_count(&status, MPI_CHAR, &count);
                        std::string bytes(static_cast<std::size_t>(count), '\0');
                        MPI_Recv(bytes.data(), count, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                        return bytes;
                    }
                }
                std::this_thread::sleep_for(pollInterval);
            }
        }

        void sendCell(int rank, int slot, std::uint64_t cell)
        {
            sendPolling(&cell, 1, MPI_UINT64_T, rank, slot);
        }

        /** A worker rank: `slots` threads, slot s running the cells rank 0 sends with tag s. A reply is
            'R' + the record line, or 'E' + the error. */
        void serveCells(const CellJob &job, std::size_t slots)
        {
            std::atomic<std::size_t> work{0};
            auto slotLoop = [&](std::size_t slot)
            {
                CellWorker self(slot, work);
                const int tag = static_cast<int>(slot);
                for (;;)
                {
                    const std::string bytes = receivePolling(0, tag);
                    std::uint64_t cell = stopCell;
                    if (bytes.size() == sizeof cell)
                        std::memcpy(&cell, bytes.data(), sizeof cell);
                    if (cell == stopCell)
                        return;
                    std::string reply;
                    try
                    {
                        self.startCell();
                        reply = job.run(static_cast<std::size_t>(cell), self);
                        reply.insert(reply.begin(), 'R');
                    }
                    catch (const std::exception &e)
                    {
                        reply = std::string("E") + e.what();
                    }
                    sendPolling(reply.data(), static_cast<int>(reply.size()), MPI_CHAR, 0, tag);
                }
            };
            std::vector<std::thread> threads;
            for (std::size_t s = 0; s < slots; ++s)
                threads.emplace_back(slotLoop, s);
            for (auto &t : threads)
                t.join();
        }
    } // namespace

    Session::Session()
    {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
        if (provided < MPI_THREAD_SERIALIZED)
        {
            MPI_Finalize();
            throw RunnerError("this MPI library does not provide MPI_THREAD_SERIALIZED");
        }
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }

    Session::~Session()
    {
        MPI_Finalize();
    }

    CellRunnerFunction Session::runner() const
    {
        const int rank = rank_, size = size_;
        return [rank, size](const std::string &folder, const CellJob &job, const CellRunOptions &options)
        {
            const std::size_t slots = std::max<std::size_t>(1, options.jobs);
            if (rank != 0)
            {
                serveCells(job, slots);
                return CellRunSummary{};
            }
            CellRunOptions distributed = options;
            distributed.jobs = slots;
            distributed.remoteWorkers = static_cast<std::size_t>(size - 1) * slots;
            distributed.remote = [slots](std::size_t worker, std::size_t cell)
            {
                const int to = 1 + static_cast<int>(worker / slots), tag = static_cast<int>(worker % slots);
                sendCell(to, tag, cell);
                const std::string reply = receivePolling(to, tag);
                if (reply.empty() || reply[0] != 'R')
                    throw RunnerError("rank " + std::to_string(to) + ": " +
                                      (reply.empty() ? "empty reply" : reply.substr(1)));
                return reply.substr(1);
            };
            // Whatever runCells does (finish, refuse the folder, fail a cell), every slot of every
            // rank is told to stop, so that all ranks reach MPI_Finalize.
            struct StopAll
            {
                int size;
                std::size_t slots;
                ~StopAll()
                {
                    for (int r = 1; r < size; ++r)
                        for (std::size_t s = 0; s < slots; ++s)
                            sendCell(r, static_cast<int>(s), stopCell);
                }
            } stopAll{size, slots};
            return runCells(folder, job, distributed);
        };
    }
} // namespace junction::mpi
