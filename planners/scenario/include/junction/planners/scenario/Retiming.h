#pragma once
// Retiming a composite path (docs/planning.md, "Retimed execution"): keep the order in which the
// plan's robots pass each place, drop the synchronization of the steps, and let every robot drive
// each of its edges at its own maximum speed as early as that order allows (a precedence graph in
// the spirit of MAPF-POST and the action dependency graph of Hönig et al.).

#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <memory>
#include <vector>

namespace junction::planners
{
    /** What retimeTrajectories learns about one set of robots at one max_step: each item's sampled
        sweep and whether two items' sweeps meet, by their poses. Paths that share moves (dRRT*'s
        successive candidates share most of theirs) are then retimed without testing those again;
        the result is the same as without it. Belongs to the robots and max_step of its first use
        and is emptied when called with others. */
    class RetimingMemo
    {
    public:
        RetimingMemo();
        ~RetimingMemo();
        RetimingMemo(RetimingMemo &&) noexcept;
        RetimingMemo &operator=(RetimingMemo &&) noexcept;
        struct Tables;

    private:
        friend std::vector<RobotTrajectory> retimeTrajectories(const std::vector<RobotSpec> &, const CompositePoses &,
                                                               double, RetimingMemo *);
        friend std::vector<double> retimedArrivalBounds(const std::vector<RobotSpec> &, const CompositePoses &, double,
                                                        const RetimingMemo *);
        std::unique_ptr<Tables> tables_;
    };

    /** The trajectories of a composite path executed asynchronously. Each robot's life is a sequence
        of items, standing at a pose or driving one step's segment, each covering an interval of the
        path's step indices. Two items of different robots whose sweeps may meet (the circumscribed
        discs along the segments, then the footprints sampled at maxStep and grown as in
        SweepSamples: conservative) are kept in the path's order: the later one starts
        only when the earlier one has ended. Items that overlap in step index and involve a standing
        robot were proven apart by the planner's synchronized checks for any timing; two drives of the
        same step whose discs meet (or that the order ties together) are kept synchronized: same start,
        the duration of the slowest. Every event is as early as these constraints allow, so no robot
        arrives later than in buildTrajectories and each drives its own segments at up to its maximum
        speed. Safe when the composite steps were conflict-free under synchronized interpolation by a
        conservative check; callers still validate. Throws PlanningError on mismatched sizes.
        `memo`, when given, keeps the sweep tests for the next paths of the same robots. */
    std::vector<RobotTrajectory> retimeTrajectories(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                                    double maxStep = defaultMaxStep, RetimingMemo *memo = nullptr);

    /** Lower bounds of the arrival times of retimeTrajectories(robots, steps) (the end of each
        robot's last drive, 0 when it never drives), without sampling a sweep: the same earliest
        events under part of its orders (those between items whose footprints surely overlap: their
        centre segments come within the sum of their half widths) and without its synchronized
        groups; with `memo` (of the same robots and maxStep), also the orders whose sweep tests it
        holds. Fewer orders make no event later, so each bound is at most the retimed arrival but
        for rounding (a few units in the last place per step). A candidate path whose bound cannot
        beat the incumbent need not be retimed. Throws PlanningError on mismatched sizes. */
    std::vector<double> retimedArrivalBounds(const std::vector<RobotSpec> &robots, const CompositePoses &steps,
                                             double maxStep = defaultMaxStep, const RetimingMemo *memo = nullptr);

    /** The sweep test of the retiming: false only when no footprint of motion a at any instant
        overlaps one of motion b at any instant, each sampled as SweepSamples does alone and grown by
        its inflation (the footprints' separating-axis test over every pair of samples whose centres
        are within the two grown half diagonals). Fast paths (a rectangle around each sweep, the
        samples near the other centre segment, one parting axis) give the same answer. */
    bool sweepsMayMeet(const FootprintMotion &a, const FootprintMotion &b, double maxStep = defaultMaxStep);
} // namespace junction::planners
