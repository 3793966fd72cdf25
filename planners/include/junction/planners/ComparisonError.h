#pragma once
// The error of `junction compare`'s results folder: records or a manifest that do not belong to the
// comparison asked for, a second writer, a run that failed. Bad planner specs stay PlanningErrors.

#include <stdexcept>

namespace junction::planners
{
    class ComparisonError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };
} // namespace junction::planners
