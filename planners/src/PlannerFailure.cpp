#include "junction/planners/PlannerFailure.h"

#include <exception>
#include <ompl/util/Console.h>

namespace junction::planners
{
    ompl::base::PlannerStatus PlannerFailure::crashed(const std::string &planner)
    {
        try
        {
            throw;
        }
        catch (const std::exception &e)
        {
            failure_ = std::string("crashed: ") + e.what();
        }
        catch (...)
        {
            failure_ = "crashed: an exception that is not a std::exception";
        }
        OMPL_ERROR("%s: %s", planner.c_str(), failure_.c_str());
        return ompl::base::PlannerStatus::CRASH;
    }
} // namespace junction::planners
