#include "junction/planners/scenario/FinalRuns.h"

#include <algorithm>
#include <cmath>

namespace junction::planners
{
    std::size_t tightenFinalRuns(const Scenario &scenario, const Objective &objective, double freeFlow,
                                 std::vector<RobotTrajectory> &trajectories, ValidationReport &report)
    {
        auto keepIfBetter = [&](std::vector<RobotTrajectory> &candidate)
        {
            ValidationReport check = validateTrajectories(scenario, candidate);
            if (!check.valid || !(objective.value(check, freeFlow) < objective.value(report, freeFlow) - 1e-9))
                return false;
            trajectories.swap(candidate);
            report = std::move(check);
            return true;
        };
        const std::size_t n = trajectories.size();
        std::vector<RobotTrajectory> faster(n);
        std::vector<std::size_t> slow; // robots whose final run gains time
        for (std::size_t i = 0; i < n; ++i)
        {
            faster[i] = finalRunAtFullSpeed(trajectories[i]);
            if (faster[i].arrival() < trajectories[i].arrival())
                slow.push_back(i);
        }
        if (slow.empty())
            return 0;
        std::vector<RobotTrajectory> all = faster;
        if (keepIfBetter(all))
            return slow.size();
        std::stable_sort(slow.begin(), slow.end(),
                         [&](std::size_t a, std::size_t b)
                         { return trajectories[a].arrival() > trajectories[b].arrival(); });
        std::size_t sped = 0;
        for (std::size_t i : slow)
        {
            std::vector<RobotTrajectory> one = trajectories;
            one[i] = faster[i];
            sped += keepIfBetter(one) ? 1 : 0;
        }
        return sped;
    }
} // namespace junction::planners
