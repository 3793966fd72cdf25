#include "junction/planners/scenario/Objective.h"

#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Trajectory.h"
#include "junction/planners/scenario/Validator.h"

#include <algorithm>
#include <cmath>

namespace junction::planners
{
    const std::vector<std::string> &Objective::names()
    {
        static const std::vector<std::string> all{"length", "makespan", "flowtime", "delay", "weighted"};
        return all;
    }

    Objective Objective::parse(const std::string &name, double weight)
    {
        const auto &all = names();
        const auto it = std::find(all.begin(), all.end(), name);
        if (it == all.end())
        {
            std::string allowed;
            for (const std::string &n : all)
                allowed += (allowed.empty() ? "" : "|") + n;
            throw PlanningError("objective: unknown objective '" + name + "', expected one of " + allowed);
        }
        if (!(weight >= 0.0) || !std::isfinite(weight))
            throw PlanningError("objective: w must be a finite number >= 0");
        Objective o;
        o.kind = static_cast<ObjectiveKind>(it - all.begin());
        o.weight = weight;
        return o;
    }

    std::string Objective::name() const
    {
        return names()[static_cast<std::size_t>(kind)];
    }

    double Objective::value(const ValidationReport &report, double freeFlow) const
    {
        switch (kind)
        {
        case ObjectiveKind::Length:
            return report.totalLength;
        case ObjectiveKind::Makespan:
            return report.makespan;
        case ObjectiveKind::Flowtime:
            return report.flowtime;
        case ObjectiveKind::Delay:
            return report.flowtime - freeFlow;
        case ObjectiveKind::Weighted:
            return report.totalLength + weight * report.flowtime;
        }
        return report.totalLength;
    }

    double Objective::value(const std::vector<RobotTrajectory> &trajectories, double freeFlow) const
    {
        ValidationReport measures;
        for (const RobotTrajectory &t : trajectories)
        {
            measures.totalLength += t.pathLength();
            measures.makespan = std::max(measures.makespan, t.arrival());
            measures.flowtime += t.arrival();
        }
        return value(measures, freeFlow);
    }
} // namespace junction::planners
