#pragma once
// Prioritized planning: Erdmann and Lozano-Perez, "On multiple moving objects", Algorithmica 2,
// 1987, in the revised form of Cap, Novak, Kleiner and Selecky, "Prioritized planning algorithms
// for trajectory coordination of multiple mobile robots", IEEE T-ASE 12(3), 2015 (each robot also
// avoids the start poses of the robots planned after it, which stand there until they move).
// Robots are planned one at a time in priority order, each on its own lattice roadmap G_i by a
// time-expanded A* (moves along edges and waits of one time step) against the timed trajectories
// of the robots before it. Details and the time model in docs/comparison.md.

#include "junction/planners/PlannerFailure.h"
#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/FootprintSweep.h"
#include "junction/planners/scenario/Scenario.h"
#include "junction/planners/scenario/Trajectory.h"

#include <memory>
#include <ompl/base/Planner.h>
#include <string>
#include <vector>

namespace junction::planners
{
    class PrioritizedPlanner : public ompl::base::Planner, public PlannerFailure
    {
    public:
        /** Scenario order, or the longest reference path first (the robots that are the hardest to
            route around go first). */
        enum class Order
        {
            Scenario,
            LongestFirst
        };

        /** `si` is the composite space (StateSpaces.h); one lattice per scenario robot. */
        PrioritizedPlanner(const ompl::base::SpaceInformationPtr &si, Scenario scenario, Lattices lattices);
        ~PrioritizedPlanner() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** solve() without the composite path: only trajectories() (dRRT*'s seed, which needs no
            OMPL path; building it was an eighth of PP's time at 48 robots). */
        ompl::base::PlannerStatus solveTrajectories(const ompl::base::PlannerTerminationCondition &ptc);
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void setOrder(Order order)
        {
            order_ = order;
        }
        Order getOrder() const
        {
            return order_;
        }
        /** "scenario" or "longest" (the OMPL parameter `order`). */
        void setOrderName(const std::string &name);
        std::string getOrderName() const;
        /** Duration of a wait and the unit edge durations are rounded up to (time units). */
        void setTimeStep(double step);
        double getTimeStep() const
        {
            return timeStep_;
        }
        /** Extra time a robot may take beyond the moment the robots before it are all parked and its
            own shortest path; after that its search gives up. */
        void setHorizon(double horizon);
        double getHorizon() const
        {
            return horizon_;
        }
        /** Resolution of the conservative robot-robot checks (FootprintSweep.h). */
        void setMaxStep(double maxStep);
        double getMaxStep() const
        {
            return maxStep_;
        }

        /** "as_planned" (default) or "full_speed": after solve(), the robots' final runs at full
            speed where the validator accepts them and the flowtime gains (tightenFinalRuns,
            FinalRuns.h), which gives back what rounding to the time step cost. solveTrajectories()
            (dRRT*'s seed) never does it. */
        void setFinalRuns(const std::string &name);
        std::string getFinalRuns() const
        {
            return fullSpeedFinalRuns_ ? "full_speed" : "as_planned";
        }

        /** After solve: robot indices in planning order. */
        const std::vector<std::size_t> &priorities() const
        {
            return priorities_;
        }
        /** After solve: the timed trajectories of the robots planned so far, by robot index (empty
            waypoints for robots not planned). */
        const std::vector<RobotTrajectory> &trajectories() const
        {
            return trajectories_;
        }
        std::size_t plannedRobots() const
        {
            return planned_;
        }

    private:
        struct Reservation;
        struct Reserved;

        std::vector<std::size_t> priorityOrder() const;
        /** Plans the robot of priority `rank` against the robots planned before it (reserved.moving)
            and the starts of those after it (reserved.standing); fills its trajectories_ entry or
            failure_. */
        bool planRobot(std::size_t rank, Reserved &reserved, const ompl::base::PlannerTerminationCondition &ptc);
        /** True when the motion over [t0, t1] may touch the reserved robot. */
        bool collides(const FootprintMotion &motion, double t0, double t1, const Reservation &other) const;
        /** The motion of collidesNarrow over [t0, t1]: the footprint's halfDiagonal, its pose at t1
            (the same for every robot it is checked against) and the steps of t0 and t1 when they
            are steps (-1 otherwise), which the reservations' tables then serve. */
        struct Window
        {
            const FootprintMotion &motion;
            double reach;
            Pose end;
            double t0, t1;
            long k0 = -1, k1 = -1;

            Window(const FootprintMotion &m, double reach, const Pose &end, double t0, double t1, long k0 = -1,
                   long k1 = -1);
            /** The pose at t1 of a motion over [t0, t1] (the same for every window of positive length). */
            static Pose endOf(const FootprintMotion &m, double t0, double t1);
        };
        /** collides() past its broad phase (the boxes over the window are not apart). */
        bool collidesNarrow(const Window &window, const Reservation &other) const;

        Scenario scenario_;
        Lattices lattices_;
        Order order_ = Order::Scenario;
        double timeStep_ = 0.25;
        double horizon_ = 60.0;
        double maxStep_ = defaultMaxStep;
        bool fullSpeedFinalRuns_ = false;
        std::size_t finalRunsTightened_ = 0;

        std::vector<std::size_t> priorities_;
        std::vector<RobotTrajectory> trajectories_;
        std::size_t planned_ = 0;
        long failedRobot_ = -1;
    };
} // namespace junction::planners
