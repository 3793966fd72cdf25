#pragma once
// What a lattice plan minimizes (docs/planning.md, "Objectives"): the paper's sum of path lengths
// (default) or a time-aware measure of the executed trajectories. The measures themselves are the
// validator's (ValidationReport); this names the objectives and turns measures into a cost.

#include <string>
#include <vector>

namespace junction::planners
{
    struct ValidationReport;
    struct RobotTrajectory;

    enum class ObjectiveKind
    {
        Length,   // sum_i L(P_i), Eq. 1
        Makespan, // max_i arrival_i
        Flowtime, // sum_i arrival_i
        Delay,    // sum_i (arrival_i - free-flow time of robot i), the baseline given (freeFlow)
        Weighted  // length + w * flowtime
    };

    struct Objective
    {
        ObjectiveKind kind = ObjectiveKind::Length;
        double weight = 0.0; // w of `weighted` (time units are converted to length by it)

        /** From the parameter values `objective` and `w`; throws PlanningError naming the allowed
            names, or that w must be a finite number >= 0. */
        static Objective parse(const std::string &name, double weight = 0.0);
        /** The names accepted by parse, in declaration order: length|makespan|flowtime|delay|weighted. */
        static const std::vector<std::string> &names();
        std::string name() const;
        /** True for every objective but `length`: the plan is then executed retimed (docs/planning.md). */
        bool timed() const
        {
            return kind != ObjectiveKind::Length;
        }
        /** The cost of validated trajectories: `freeFlow` is sum_i d_i / v_i, the baseline of `delay`
            (dRRT*: the shortest lattice paths; the lattice problem: the reference routes). */
        double value(const ValidationReport &report, double freeFlow) const;
        /** The same value measured on trajectories that are not validated yet (a robot arrives at its
            last waypoint, as for the validator): how dRRT* compares its candidate executions. */
        double value(const std::vector<RobotTrajectory> &trajectories, double freeFlow) const;
    };
} // namespace junction::planners
