#include "junction/planners/PrioritizedPlanner.h"

#include "junction/framework/Format.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <queue>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;

    /** Another robot the planned one must avoid: a timed trajectory (a single waypoint for a robot
        standing at its start). */
    struct PrioritizedPlanner::Reservation
    {
        RobotTrajectory trajectory;
        double length = 3.2;
        double width = 0.8;
        std::size_t robot = 0;
        /** Broad phase: per time bucket [b w, (b + 1) w) the box of the centre over it, grown by the
            half diagonal; the last box holds from the arrival on (the robot stands at its goal). */
        struct Box
        {
            double loX, loY, hiX, hiY;
        };
        std::vector<Box> buckets;
        double bucket = 1.0;

        Reservation(RobotTrajectory t, double l, double w, std::size_t r, double bucketWidth);
        /** True when the footprint doing `motion` over [t0, t1] stays more than a rounding margin
            away from this robot's boxes: every piece collides() would check then has its bounding
            circles apart, so motionsMayCollide answers false for each (exact: skips no collision). */
        bool apartOver(const FootprintMotion &motion, double t0, double t1) const;
    };

    namespace
    {
        constexpr double boxMargin = 1e-6; // metres, far above the rounding of the centre distances
    }

    PrioritizedPlanner::Reservation::Reservation(RobotTrajectory t, double l, double w, std::size_t r,
                                                 double bucketWidth)
      : trajectory(std::move(t))
      , length(l)
      , width(w)
      , robot(r)
      , bucket(bucketWidth)
    {
        const auto &p = trajectory.waypoints;
        const double reach = halfDiagonal(length, width);
        auto index = [&](double time) { return static_cast<std::size_t>(std::max(0.0, time) / bucket); };
        buckets.assign(index(p.back().t) + 1,
                       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
        // Each segment's box in every bucket it spans (the robot moves linearly along it); before the
        // first waypoint the robot stands at it.
        auto add = [&](const Pose &a, const Pose &b, double from, double to)
        {
            for (std::size_t k = index(from), last = index(to); k <= last; ++k)
            {
                Box &box = buckets[k];
                box.loX = std::min({box.loX, a.x - reach, b.x - reach});
                box.loY = std::min({box.loY, a.y - reach, b.y - reach});
                box.hiX = std::max({box.hiX, a.x + reach, b.x + reach});
                box.hiY = std::max({box.hiY, a.y + reach, b.y + reach});
            }
        };
        add(p.front().pose, p.front().pose, 0.0, p.front().t);
        for (std::size_t k = 1; k < p.size(); ++k)
            add(p[k - 1].pose, p[k].pose, p[k - 1].t, p[k].t);
        add(p.back().pose, p.back().pose, p.back().t, p.back().t);
    }

    bool PrioritizedPlanner::Reservation::apartOver(const FootprintMotion &motion, double t0, double t1) const
    {
        const double reach = halfDiagonal(motion.length, motion.width);
        const double loX = std::min(motion.from.x, motion.to.x) - reach,
                     hiX = std::max(motion.from.x, motion.to.x) + reach;
        const double loY = std::min(motion.from.y, motion.to.y) - reach,
                     hiY = std::max(motion.from.y, motion.to.y) + reach;
        const std::size_t last = buckets.size() - 1;
        for (std::size_t k = std::min(last, static_cast<std::size_t>(std::max(0.0, t0) / bucket)),
                         end = std::min(last, static_cast<std::size_t>(std::max(0.0, t1) / bucket));
             k <= end; ++k)
        {
            const Box &b = buckets[k];
            if (!(b.loX - hiX > boxMargin || loX - b.hiX > boxMargin || b.loY - hiY > boxMargin ||
                  loY - b.hiY > boxMargin))
                return false;
        }
        return true;
    }

    namespace
    {
        constexpr double roundingSlack = 1e-9;

        std::string describe(const RobotSpec &r, std::size_t rank, std::size_t count)
        {
            return "robot " + r.id + " (priority " + std::to_string(rank + 1) + " of " + std::to_string(count) + ")";
        }

        /** Removes the inner waypoints of every run of equal poses and the standing still at the end. */
        void compress(std::vector<Waypoint> &w)
        {
            auto same = [](const Pose &a, const Pose &b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; };
            std::vector<Waypoint> out;
            for (std::size_t k = 0; k < w.size(); ++k)
            {
                const bool innerOfRun =
                    k > 0 && k + 1 < w.size() && same(w[k - 1].pose, w[k].pose) && same(w[k].pose, w[k + 1].pose);
                if (!innerOfRun)
                    out.push_back(w[k]);
            }
            while (out.size() > 1 && same(out[out.size() - 1].pose, out[out.size() - 2].pose))
                out.pop_back();
            w = std::move(out);
        }
    } // namespace

    PrioritizedPlanner::PrioritizedPlanner(const ob::SpaceInformationPtr &si, Scenario scenario, Lattices lattices)
      : ob::Planner(si, "PP")
      , scenario_(std::move(scenario))
      , lattices_(std::move(lattices))
    {
        if (lattices_.size() != scenario_.robots.size() || lattices_.empty())
            throw PlanningError("prioritized planning: needs one lattice per robot and at least one robot");
        if (!si->getStateSpace()->isCompound() ||
            si->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspaceCount() != scenario_.robots.size())
            throw PlanningError("prioritized planning: the state space must be the composite space of the robots");
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        declareParam<std::string>("order", this, &PrioritizedPlanner::setOrderName, &PrioritizedPlanner::getOrderName,
                                  "scenario,longest");
        declareParam<double>("time_step", this, &PrioritizedPlanner::setTimeStep, &PrioritizedPlanner::getTimeStep,
                             "0.01:0.05:10.");
        declareParam<double>("horizon", this, &PrioritizedPlanner::setHorizon, &PrioritizedPlanner::getHorizon,
                             "0.:10.:100000.");
        declareParam<double>("max_step", this, &PrioritizedPlanner::setMaxStep, &PrioritizedPlanner::getMaxStep,
                             "0.001:0.01:1.");
    }

    PrioritizedPlanner::~PrioritizedPlanner() = default;

    void PrioritizedPlanner::setOrderName(const std::string &name)
    {
        if (name == "scenario")
            order_ = Order::Scenario;
        else if (name == "longest")
            order_ = Order::LongestFirst;
        else
            throw PlanningError("PP: order must be 'scenario' or 'longest', not '" + name + "'");
    }

    std::string PrioritizedPlanner::getOrderName() const
    {
        return order_ == Order::Scenario ? "scenario" : "longest";
    }

    void PrioritizedPlanner::setTimeStep(double step)
    {
        if (!(step > 0.0))
            throw PlanningError("PP: time_step must be positive");
        timeStep_ = step;
    }

    void PrioritizedPlanner::setHorizon(double horizon)
    {
        if (!(horizon >= 0.0))
            throw PlanningError("PP: horizon must be >= 0");
        horizon_ = horizon;
    }

    void PrioritizedPlanner::setMaxStep(double maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("PP: max_step must be positive");
        maxStep_ = maxStep;
    }

    void PrioritizedPlanner::clear()
    {
        ob::Planner::clear();
        priorities_.clear();
        trajectories_.clear();
        failure_.clear();
        planned_ = 0;
        failedRobot_ = -1;
    }

    std::vector<std::size_t> PrioritizedPlanner::priorityOrder() const
    {
        std::vector<std::size_t> order(scenario_.robots.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        if (order_ == Order::LongestFirst)
            std::stable_sort(order.begin(), order.end(),
                             [this](std::size_t a, std::size_t b)
                             { return lattices_[a]->pathLength() > lattices_[b]->pathLength(); });
        return order;
    }

    bool PrioritizedPlanner::collides(const FootprintMotion &motion, double t0, double t1,
                                      const Reservation &other) const
    {
        if (other.apartOver(motion, t0, t1))
            return false;
        const auto &w = other.trajectory.waypoints;
        const double span = t1 - t0;
        auto next = std::upper_bound(w.begin(), w.end(), t0, [](double t, const Waypoint &p) { return t < p.t; });
        double a = t0;
        Pose mineA = motion.from;
        Pose theirA = other.trajectory.poseAt(a);
        for (;;)
        {
            // The other robot moves linearly between its waypoints: split the window at them, so that
            // both robots move linearly (synchronized) within every piece.
            const double b = next != w.end() && next->t < t1 ? next->t : t1;
            const Pose mineB = span > 0.0 ? poseOnMotion(motion.from, motion.to, (b - t0) / span) : motion.to;
            const Pose theirB = other.trajectory.poseAt(b);
            if (motionsMayCollide({mineA, mineB, motion.length, motion.width},
                                  {theirA, theirB, other.length, other.width}, maxStep_))
                return true;
            if (b >= t1)
                return false;
            a = b;
            mineA = mineB;
            theirA = theirB;
            ++next;
        }
    }

    bool PrioritizedPlanner::planRobot(std::size_t r, const std::vector<std::size_t> &before,
                                       const std::vector<std::size_t> &after,
                                       const ob::PlannerTerminationCondition &ptc)
    {
        const RobotSpec &robot = scenario_.robots[r];
        const LatticeRoadmap &lattice = *lattices_[r];
        const LatticeGraph &g = lattice.graph();
        const std::string who = describe(robot, before.size(), scenario_.robots.size());
        const std::size_t nv = lattice.numVertices();
        const auto start = static_cast<std::size_t>(lattice.start());
        const auto goal = static_cast<std::size_t>(lattice.goal());
        const double stepLength = robot.maxSpeed * timeStep_;
        if (!(lattice.costToGo()[start] < LatticeRoadmap::unreachable))
        {
            failure_ = who + ": its lattice does not connect its start to its goal";
            return false;
        }

        // Dynamic reservations: the robots planned before; static ones: the starts of those after.
        // Their broad phase buckets time by 8 steps (a few edges of a robot).
        const double bucketWidth = 8.0 * timeStep_;
        std::vector<Reservation> moving, standing;
        double lastArrival = 0.0;
        for (std::size_t j : before)
        {
            const RobotSpec &o = scenario_.robots[j];
            moving.emplace_back(trajectories_[j], o.length, o.width, j, bucketWidth);
            lastArrival = std::max(lastArrival, trajectories_[j].arrival());
        }
        for (std::size_t j : after)
        {
            const RobotSpec &o = scenario_.robots[j];
            RobotTrajectory parked;
            parked.id = o.id;
            parked.waypoints = {{0.0, o.start}};
            standing.emplace_back(std::move(parked), o.length, o.width, j, bucketWidth);
        }

        // The goal must be free for good from the arrival on: after the last moment a robot before
        // this one passes over it, and never under a parked robot or a waiting start.
        const Pose goalPose = g[goal].pose;
        const FootprintMotion parkedHere{goalPose, goalPose, robot.length, robot.width};
        double goalFreeFrom = 0.0;
        for (const Reservation &o : standing)
            if (collides(parkedHere, 0.0, 0.0, o))
            {
                failure_ =
                    who + ": its goal overlaps the start of robot " + o.trajectory.id + ", which is planned after it";
                return false;
            }
        for (const Reservation &o : moving)
        {
            const auto &w = o.trajectory.waypoints;
            const double end = w.back().t;
            if (collides(parkedHere, end, end, o))
            {
                failure_ = who + ": its goal is blocked by robot " + o.trajectory.id + ", which parks there";
                return false;
            }
            for (std::size_t k = 1; k < w.size(); ++k)
                if (collides(parkedHere, w[k - 1].t, w[k].t, o))
                    goalFreeFrom = std::max(goalFreeFrom, w[k].t);
        }
        const auto goalFreeStep = static_cast<long>(std::ceil(goalFreeFrom / timeStep_ - roundingSlack));
        const double deadline =
            std::max(lastArrival, goalFreeFrom) + 2.0 * lattice.costToGo()[start] / robot.maxSpeed + horizon_;
        const auto lastStep = static_cast<long>(std::ceil(deadline / timeStep_));

        // Flat out-edges with their durations in steps (rounded up, so no edge is driven faster
        // than the robot's maximum speed), and the static checks, cached per edge and per vertex.
        std::vector<std::size_t> firstOut(nv + 1, 0);
        std::vector<std::size_t> target;
        std::vector<long> steps;
        for (std::size_t v = 0; v < nv; ++v)
        {
            firstOut[v] = target.size();
            for (const auto &e : boost::make_iterator_range(boost::out_edges(v, g)))
            {
                target.push_back(boost::target(e, g));
                steps.push_back(std::max(1L, static_cast<long>(std::ceil(g[e].length / stepLength - roundingSlack))));
            }
        }
        firstOut[nv] = target.size();
        std::vector<std::int8_t> edgeStatic(target.size(), -1), waitStatic(nv, -1);
        auto staticFree = [&](const FootprintMotion &m, std::int8_t &cached)
        {
            if (cached < 0)
            {
                cached = 1;
                for (const Reservation &o : standing)
                    if (collides(m, 0.0, 1.0, o))
                    {
                        cached = 0;
                        break;
                    }
            }
            return cached == 1;
        };
        auto dynamicFree = [&](const FootprintMotion &m, long k0, long k1)
        {
            for (const Reservation &o : moving)
                if (collides(m, static_cast<double>(k0) * timeStep_, static_cast<double>(k1) * timeStep_, o))
                    return false;
            return true;
        };
        auto heuristic = [&](std::size_t v, long k)
        {
            const auto h = static_cast<long>(std::ceil(lattice.costToGo()[v] / stepLength - roundingSlack));
            return std::max(h, goalFreeStep - k);
        };

        // Time-expanded A* over (vertex, step), minimizing the arrival step.
        struct Node
        {
            std::size_t v;
            long k;
            long parent;
        };
        std::vector<Node> nodes;
        using Entry = std::tuple<long, long, std::size_t>; // f, -k (deeper first), node
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        std::vector<std::uint8_t> closed(nv * static_cast<std::size_t>(lastStep + 1), 0);
        auto push = [&](std::size_t v, long k, long parent)
        {
            nodes.push_back({v, k, parent});
            open.emplace(k + heuristic(v, k), -k, nodes.size() - 1);
        };
        const Pose startPose = g[start].pose;
        if (!staticFree({startPose, startPose, robot.length, robot.width}, waitStatic[start]))
        {
            failure_ = who + ": its start overlaps the start of a robot planned after it";
            return false;
        }
        push(start, 0, -1);
        long found = -1;
        std::size_t expansions = 0;
        while (!open.empty())
        {
            if ((++expansions & 255u) == 0 && ptc())
            {
                failure_ = "time limit reached while planning " + who;
                return false;
            }
            const std::size_t n = std::get<2>(open.top());
            open.pop();
            const Node node = nodes[n];
            std::uint8_t &seen =
                closed[node.v * static_cast<std::size_t>(lastStep + 1) + static_cast<std::size_t>(node.k)];
            if (seen)
                continue;
            seen = 1;
            if (node.v == goal && node.k >= goalFreeStep)
            {
                found = static_cast<long>(n);
                break;
            }
            const Pose here = g[node.v].pose;
            const FootprintMotion wait{here, here, robot.length, robot.width};
            if (node.k + 1 <= lastStep && staticFree(wait, waitStatic[node.v]) && dynamicFree(wait, node.k, node.k + 1))
                push(node.v, node.k + 1, static_cast<long>(n));
            for (std::size_t e = firstOut[node.v]; e < firstOut[node.v + 1]; ++e)
            {
                const long k1 = node.k + steps[e];
                if (k1 > lastStep ||
                    closed[target[e] * static_cast<std::size_t>(lastStep + 1) + static_cast<std::size_t>(k1)])
                    continue;
                const FootprintMotion move{here, g[target[e]].pose, robot.length, robot.width};
                if (staticFree(move, edgeStatic[e]) && dynamicFree(move, node.k, k1))
                    push(target[e], k1, static_cast<long>(n));
            }
        }
        if (found < 0)
        {
            failure_ = who + ": no conflict-free path on its lattice until t = " +
                       formatFixed(static_cast<double>(lastStep) * timeStep_, 1) + " (horizon " +
                       formatFixed(horizon_, 1) + ")";
            return false;
        }

        RobotTrajectory &t = trajectories_[r];
        t.id = robot.id;
        t.length = robot.length;
        t.width = robot.width;
        t.maxSpeed = robot.maxSpeed;
        t.waypoints.clear();
        for (long n = found; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent)
        {
            const Node &node = nodes[static_cast<std::size_t>(n)];
            t.waypoints.push_back({static_cast<double>(node.k) * timeStep_, g[node.v].pose});
        }
        std::reverse(t.waypoints.begin(), t.waypoints.end());
        compress(t.waypoints);
        return true;
    }

    ob::PlannerStatus PrioritizedPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    try
    {
        checkValidity();
        if (const auto refused =
                checkScenarioEnds(*this, pis_.nextStart(), startPoses(scenario_), goalPoses(scenario_)))
            return *refused;

        const std::size_t n = scenario_.robots.size();
        priorities_ = priorityOrder();
        trajectories_.assign(n, {});
        failure_.clear();
        planned_ = 0;
        failedRobot_ = -1;
        for (std::size_t rank = 0; rank < n; ++rank)
        {
            const std::vector<std::size_t> before(priorities_.begin(), priorities_.begin() + static_cast<long>(rank));
            const std::vector<std::size_t> after(priorities_.begin() + static_cast<long>(rank) + 1, priorities_.end());
            if (!planRobot(priorities_[rank], before, after, ptc))
            {
                failedRobot_ = static_cast<long>(priorities_[rank]);
                OMPL_INFORM("%s: %s", getName().c_str(), failure_.c_str());
                return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
            }
            ++planned_;
        }

        // The composite path: every robot's pose at every waypoint time of any robot. Within two
        // consecutive times every robot moves linearly, so the composite steps are the same motion.
        const CompositePoses steps = compositePoses(trajectories_);
        auto path = std::make_shared<ompl::geometric::PathGeometric>(compositePath(si_, steps));
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    catch (...) // an exception must not leave solve() (PlannerFailure.h)
    {
        return crashed(getName());
    }

    void PrioritizedPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["planned robots INTEGER"] = std::to_string(planned_);
        data.properties["failed robot INTEGER"] = std::to_string(failedRobot_);
    }
} // namespace junction::planners
