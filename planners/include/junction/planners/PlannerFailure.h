#pragma once
// Why a Junction planner's last solve() failed, for the run's record. An exception must not leave
// solve(): under ompl::tools::Benchmark (junction compare) it unwinds past the joinable progress
// thread and ends the process ("terminate called without an active exception"). Each Junction
// planner's solve() is a function-try-block whose handler is crashed(): the run becomes CRASH with
// the message, and the comparison goes on.

#include <ompl/base/PlannerStatus.h>
#include <string>

namespace junction::planners
{
    class PlannerFailure
    {
    public:
        virtual ~PlannerFailure() = default;
        /** After a failed solve: why (the robot that could not be planned, the exception's message);
            empty on success or when the planner said nothing. */
        const std::string &failure() const
        {
            return failure_;
        }

    protected:
        /** In a catch handler: keeps the current exception's message as the failure, logs it and
            returns PlannerStatus::CRASH. */
        ompl::base::PlannerStatus crashed(const std::string &planner);

        std::string failure_;
    };
} // namespace junction::planners
