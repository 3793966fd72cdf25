#pragma once
// The cell runner over MPI ranks (docs/studies.md, "Across machines"). Every rank builds the same
// job; rank 0 runs runCells with its own workers plus one remote worker per slot of every other
// rank, so it alone writes and fsyncs the records file and resume, report and kill-safety are those
// of a local run. A remote worker hands its rank the next cell as soon as that rank is done with the
// last one (dynamic scheduling); the other ranks only run the cells they are sent.

#include "junction/framework/study/CellRunner.h"

#include <memory>

namespace junction::mpi
{
    /** MPI for the lifetime of the object (MPI_Init_thread ... MPI_Finalize). */
    class Session
    {
    public:
        Session();
        ~Session();
        Session(const Session &) = delete;
        Session &operator=(const Session &) = delete;

        int rank() const
        {
            return rank_;
        }
        int size() const
        {
            return size_;
        }

        /** A runner for CellRunOptions' clients. On rank 0 it is runCells with `jobs` local and
            (size - 1) * jobs remote workers; on the other ranks it runs the cells rank 0 sends, `jobs`
            at a time, until rank 0 is done, and returns an empty summary. */
        CellRunnerFunction runner() const;

    private:
        int rank_ = 0;
        int size_ = 1;
    };
} // namespace junction::mpi
