#pragma once
// Reference planning for robots without a reference prints OMPL's progress: the tests that load such
// scenarios include this to keep OMPL to warnings.

#include <ompl/util/Console.h>

namespace junction::test
{
    /** Set once, when the test binary starts (an inline variable: one per program). */
    inline const bool omplWarningsOnly = []
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        return true;
    }();
} // namespace junction::test
