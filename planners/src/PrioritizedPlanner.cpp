#include "junction/planners/PrioritizedPlanner.h"

#include "junction/framework/Format.h"
#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/scenario/FinalRuns.h"
#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;

    namespace
    {
        constexpr double boxMargin = 1e-6; // metres, far above the rounding of the centre distances
    }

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
        double reach = 0.0; // halfDiagonal of the footprint
        /** For the moving robots, per step k (time k timeStep, from 0 to the first step at or after
            the arrival): the first waypoint after it, and the pose there as poseAt gives it, made
            when first asked (most never are). The narrow phase's windows start and end on steps. */
        std::vector<std::uint32_t> stepNext;
        mutable std::vector<Pose> stepPoses; // x is NaN until made
        double timeStep = 0.0;

        void tableSteps(double step);
        const Pose &stepPose(std::size_t k) const
        {
            Pose &p = stepPoses[k];
            if (std::isnan(p.x))
                p = trajectory.poseAt(static_cast<double>(k) * timeStep, trajectory.waypoints.begin() + stepNext[k]);
            return p;
        }

        Reservation(RobotTrajectory t, double l, double w, std::size_t r, double bucketWidth);
        /** The box of the centre of `motion` grown by `reach`, its half diagonal. */
        static Box sweptBox(const FootprintMotion &motion, double reach);
        /** True when the boxes are more than a rounding margin apart on an axis. */
        static bool apart(const Box &a, const Box &b)
        {
            return a.loX - b.hiX > boxMargin || b.loX - a.hiX > boxMargin || a.loY - b.hiY > boxMargin ||
                   b.loY - a.hiY > boxMargin;
        }
        /** The bucket of time t (clamped at 0, not at this robot's last bucket). */
        std::size_t bucketOf(double t) const
        {
            return static_cast<std::size_t>(std::max(0.0, t) / bucket);
        }
        /** True when the footprint doing a motion with swept box `swept` over [t0, t1] stays more
            than a rounding margin away from this robot's boxes: every piece collides() would check
            then has its bounding circles apart, so motionsMayCollide answers false for each (exact:
            skips no collision). */
        bool apartOver(const Box &swept, double t0, double t1) const;
    };

    /** The reservations of one solve: the robots planned so far (moving) and every robot's start
        (standing, by rank), with a broad phase over the moving ones that finds, for a motion over
        a time window, exactly the robots whose apartOver is false, visiting few of the others. */
    struct PrioritizedPlanner::Reserved
    {
        using Box = Reservation::Box;
        std::vector<Reservation> moving;   // by rank
        std::vector<Reservation> standing; // by rank

        /** The boxes of every moving robot's buckets before its last one, per bucket in a hashed
            grid of cells (a box in every cell it touches, a slot per cell, cells that share a slot
            share its list); each robot's last box, which holds from its last bucket on, in one
            more such grid. A box the grid cannot hold in few cells goes to its layer's wide list,
            which every query visits. Every list is a chain of nodes. */
        static constexpr double cellSize = 8.0;   // metres: about a bucket box of a robot
        static constexpr std::size_t slots = 256; // per layer, a power of two
        static constexpr long wideCells = 16;     // a box over more cells than this per axis is wide
        struct Node
        {
            Box box;
            std::uint32_t who; // index into moving
            std::int32_t next; // the next node of the chain, or -1
        };
        std::vector<Node> nodes;
        std::vector<std::int32_t> heads;       // layer (bucket) x (slots + 1): the last is the wide list
        std::vector<std::int32_t> parkedHeads; // the same, one layer
        std::vector<std::size_t> parkedFrom;   // per moving robot: its last bucket
        std::vector<std::size_t> seenAt;       // per moving robot: the query that visited it last
        std::size_t query = 0;

        /** planRobot's search nodes and queue, kept from one robot to the next: their memory is
            reused instead of grown (copied) again for each. */
        struct SearchNode
        {
            std::size_t v;
            long k;
            long parent;
            long edge; // flat out-edge index of the motion into v, or -1 for a wait
        };
        std::vector<SearchNode> searchNodes;
        /** The search's queue: by f, then deeper first, then push order, as a heap of those three
            would give. A bucket per f, each a heap of (lastStep - k, push order) packed in one
            word: a sift step compares one integer, over the few nodes of one f. */
        class SearchQueue
        {
        public:
            void clear()
            {
                for (std::size_t f = lo_; f < hi_; ++f)
                    buckets_[f].clear();
                lo_ = std::numeric_limits<std::size_t>::max();
                hi_ = 0;
                size_ = 0;
            }
            bool empty() const
            {
                return size_ == 0;
            }
            void push(std::size_t f, std::uint64_t key)
            {
                if (f >= buckets_.size())
                    buckets_.resize(f + 1);
                std::vector<std::uint64_t> &b = buckets_[f];
                b.push_back(key);
                std::push_heap(b.begin(), b.end(), std::greater<>{});
                lo_ = std::min(lo_, f);
                hi_ = std::max(hi_, f + 1);
                ++size_;
            }
            /** The first key of the lowest f; not empty(). */
            std::uint64_t pop()
            {
                while (buckets_[lo_].empty())
                    ++lo_;
                std::vector<std::uint64_t> &b = buckets_[lo_];
                std::pop_heap(b.begin(), b.end(), std::greater<>{});
                const std::uint64_t key = b.back();
                b.pop_back();
                --size_;
                return key;
            }

        private:
            std::vector<std::vector<std::uint64_t>> buckets_;
            std::size_t lo_ = std::numeric_limits<std::size_t>::max(); // no bucket below holds a key
            std::size_t hi_ = 0;                                       // nor any from here on
            std::size_t size_ = 0;
        };
        SearchQueue searchQueue;

        Reserved()
          : parkedHeads(slots + 1, -1)
        {
        }

        static long cell(double v)
        {
            return static_cast<long>(std::floor(v / cellSize));
        }
        static std::size_t slot(long cx, long cy)
        {
            return (static_cast<std::size_t>(cx) * 73856093u ^ static_cast<std::size_t>(cy) * 19349663u) & (slots - 1);
        }
        /** The cells of [lo, hi] per axis, or false when the box is wide (or not finite). */
        static bool cells(double loX, double loY, double hiX, double hiY, long &x0, long &y0, long &x1, long &y1)
        {
            if (!(hiX - loX < wideCells * cellSize && hiY - loY < wideCells * cellSize))
                return false;
            x0 = cell(loX), y0 = cell(loY), x1 = cell(hiX), y1 = cell(hiY);
            return true;
        }

        void insert(std::int32_t *layer, const Box &b, std::uint32_t who)
        {
            auto push = [&](std::int32_t &head)
            {
                nodes.push_back({b, who, head});
                head = static_cast<std::int32_t>(nodes.size() - 1);
            };
            if (!(b.loX <= b.hiX && b.loY <= b.hiY))
                return; // empty: apart from everything
            // Grown by twice the test's margin: a box within the margin of a query box shares a cell.
            constexpr double grow = 2.0 * boxMargin;
            long x0, y0, x1, y1;
            if (!cells(b.loX - grow, b.loY - grow, b.hiX + grow, b.hiY + grow, x0, y0, x1, y1))
                return push(layer[slots]);
            for (long cx = x0; cx <= x1; ++cx)
                for (long cy = y0; cy <= y1; ++cy)
                    push(layer[slot(cx, cy)]);
        }

        void addMoving(Reservation r)
        {
            const auto who = static_cast<std::uint32_t>(moving.size());
            const std::size_t last = r.buckets.size() - 1;
            if (heads.size() < last * (slots + 1))
                heads.resize(last * (slots + 1), -1);
            for (std::size_t k = 0; k < last; ++k)
                insert(&heads[k * (slots + 1)], r.buckets[k], who);
            insert(parkedHeads.data(), r.buckets[last], who);
            parkedFrom.push_back(last);
            seenAt.push_back(0);
            moving.push_back(std::move(r));
        }

        /** Calls near(j) for every moving robot j whose apartOver(swept, t0, t1) is false, once each,
            until one returns true; returns whether one did. */
        template <class Near> bool anyNear(const Box &swept, double t0, double t1, Near near)
        {
            if (moving.empty())
                return false;
            ++query;
            const std::size_t k0 = moving.front().bucketOf(t0), k1 = moving.front().bucketOf(t1);
            long x0 = 0, y0 = 0, x1 = -1, y1 = -1;
            const bool narrow = cells(swept.loX, swept.loY, swept.hiX, swept.hiY, x0, y0, x1, y1);
            // Moving robots in k0..k1, each from its bucket's boxes; parked ones from k1 on.
            auto chain = [&](const std::int32_t *layer, std::size_t at, bool parked)
            {
                for (std::int32_t n = layer[at]; n >= 0; n = nodes[static_cast<std::size_t>(n)].next)
                {
                    const Node &node = nodes[static_cast<std::size_t>(n)];
                    if (Reservation::apart(node.box, swept) || seenAt[node.who] == query ||
                        (parked && parkedFrom[node.who] > k1))
                        continue;
                    seenAt[node.who] = query;
                    if (near(node.who))
                        return true;
                }
                return false;
            };
            auto layer = [&](const std::int32_t *heads, bool parked)
            {
                if (chain(heads, slots, parked))
                    return true;
                if (!narrow)
                {
                    for (std::size_t at = 0; at < slots; ++at)
                        if (chain(heads, at, parked))
                            return true;
                    return false;
                }
                for (long cx = x0; cx <= x1; ++cx)
                    for (long cy = y0; cy <= y1; ++cy)
                        if (chain(heads, slot(cx, cy), parked))
                            return true;
                return false;
            };
            const std::size_t layers = heads.size() / (slots + 1);
            for (std::size_t k = k0; k <= k1 && k < layers; ++k)
                if (layer(&heads[k * (slots + 1)], false))
                    return true;
            return layer(parkedHeads.data(), true);
        }
    };

    void PrioritizedPlanner::Reservation::tableSteps(double step)
    {
        timeStep = step;
        const auto &w = trajectory.waypoints;
        auto next = w.begin();
        for (std::size_t k = 0;; ++k)
        {
            const double t = static_cast<double>(k) * timeStep; // as planRobot's windows
            next = trajectory.firstAfter(t, next);
            stepNext.push_back(static_cast<std::uint32_t>(next - w.begin()));
            if (t >= w.back().t)
            {
                stepPoses.assign(stepNext.size(), {std::nan(""), 0.0, 0.0});
                return;
            }
        }
    }

    PrioritizedPlanner::Reservation::Reservation(RobotTrajectory t, double l, double w, std::size_t r,
                                                 double bucketWidth)
      : trajectory(std::move(t))
      , length(l)
      , width(w)
      , robot(r)
      , bucket(bucketWidth)
      , reach(halfDiagonal(l, w))
    {
        const auto &p = trajectory.waypoints;
        buckets.assign(bucketOf(p.back().t) + 1,
                       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
        // Each segment's box in every bucket it spans (the robot moves linearly along it); before the
        // first waypoint the robot stands at it.
        auto add = [&](const Pose &a, const Pose &b, double from, double to)
        {
            for (std::size_t k = bucketOf(from), last = bucketOf(to); k <= last; ++k)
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

    PrioritizedPlanner::Reservation::Box PrioritizedPlanner::Reservation::sweptBox(const FootprintMotion &motion,
                                                                                   double reach)
    {
        return {std::min(motion.from.x, motion.to.x) - reach, std::min(motion.from.y, motion.to.y) - reach,
                std::max(motion.from.x, motion.to.x) + reach, std::max(motion.from.y, motion.to.y) + reach};
    }

    bool PrioritizedPlanner::Reservation::apartOver(const Box &swept, double t0, double t1) const
    {
        const std::size_t last = buckets.size() - 1;
        for (std::size_t k = std::min(last, bucketOf(t0)), end = std::min(last, bucketOf(t1)); k <= end; ++k)
            if (!apart(buckets[k], swept))
                return false;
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
        declareParam<std::string>("final_runs", this, &PrioritizedPlanner::setFinalRuns,
                                  &PrioritizedPlanner::getFinalRuns, "as_planned,full_speed");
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

    void PrioritizedPlanner::setFinalRuns(const std::string &name)
    {
        if (name != "as_planned" && name != "full_speed")
            throw PlanningError("PP: final_runs must be 'as_planned' or 'full_speed', not '" + name + "'");
        fullSpeedFinalRuns_ = name == "full_speed";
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
        finalRunsTightened_ = 0;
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
        const Window window(motion, halfDiagonal(motion.length, motion.width), Window::endOf(motion, t0, t1), t0, t1);
        return !other.apartOver(Reservation::sweptBox(motion, window.reach), t0, t1) && collidesNarrow(window, other);
    }

    Pose PrioritizedPlanner::Window::endOf(const FootprintMotion &m, double t0, double t1)
    {
        return t1 - t0 > 0.0 ? poseOnMotion(m.from, m.to, (t1 - t0) / (t1 - t0)) : m.to; // collidesNarrow's last piece
    }

    PrioritizedPlanner::Window::Window(const FootprintMotion &m, double r, const Pose &e, double t0, double t1, long k0,
                                       long k1)
      : motion(m)
      , reach(r)
      , end(e)
      , t0(t0)
      , t1(t1)
      , k0(k0)
      , k1(k1)
    {
    }

    bool PrioritizedPlanner::collidesNarrow(const Window &window, const Reservation &other) const
    {
        const auto &[motion, reach, end, t0, t1, k0, k1] = window;
        // The reservations' waypoint times strictly increase (PP's own plans, steps of timeStep_,
        // and single-waypoint starts): the walk below relies on it.
        const auto &w = other.trajectory.waypoints;
        const double span = t1 - t0;
        // Steps past the table are at or after the arrival, as its last one: the same pose.
        const bool stepped = k0 >= 0 && !other.stepPoses.empty();
        auto step = [&](long k) { return std::min(static_cast<std::size_t>(k), other.stepPoses.size() - 1); };
        auto next = stepped
                        ? w.begin() + other.stepNext[step(k0)]
                        : std::upper_bound(w.begin(), w.end(), t0, [](double t, const Waypoint &p) { return t < p.t; });
        double a = t0;
        Pose mineA = motion.from;
        Pose theirA = stepped ? other.stepPose(step(k0)) : other.trajectory.poseAt(a, next);
        for (;;)
        {
            // The other robot moves linearly between its waypoints: split the window at them, so that
            // both robots move linearly (synchronized) within every piece.
            const bool last = !(next != w.end() && next->t < t1);
            const double b = last ? t1 : next->t;
            const Pose mineB = last         ? end
                               : span > 0.0 ? poseOnMotion(motion.from, motion.to, (b - t0) / span)
                                            : motion.to;
            // poseAt(b) without its search: the first waypoint later than b is next, or the one
            // after it when next is at b.
            const Pose theirB = last && stepped
                                    ? other.stepPose(step(k1))
                                    : other.trajectory.poseAt(b, next != w.end() && next->t <= b ? next + 1 : next);
            if (motionsMayCollide({mineA, mineB, motion.length, motion.width}, reach,
                                  {theirA, theirB, other.length, other.width}, other.reach, maxStep_))
                return true;
            if (b >= t1)
                return false;
            a = b;
            mineA = mineB;
            theirA = theirB;
            ++next;
        }
    }

    bool PrioritizedPlanner::planRobot(std::size_t rank, Reserved &reserved, const ob::PlannerTerminationCondition &ptc)
    {
        const std::size_t r = priorities_[rank];
        const RobotSpec &robot = scenario_.robots[r];
        const LatticeRoadmap &lattice = *lattices_[r];
        const LatticeGraph &g = lattice.graph();
        const std::string who = describe(robot, rank, scenario_.robots.size());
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
        const std::vector<Reservation> &moving = reserved.moving;
        const auto standing = std::span(reserved.standing).subspan(rank + 1);
        double lastArrival = 0.0;
        for (const Reservation &o : moving)
            lastArrival = std::max(lastArrival, o.trajectory.arrival());
        const double reach = halfDiagonal(robot.length, robot.width);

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
        const Reservation::Box parkedBox = Reservation::sweptBox(parkedHere, reach);
        for (const Reservation &o : moving)
        {
            const auto &w = o.trajectory.waypoints;
            const double end = w.back().t;
            if (collides(parkedHere, end, end, o))
            {
                failure_ = who + ": its goal is blocked by robot " + o.trajectory.id + ", which parks there";
                return false;
            }
            // Every bucket of o apart from the goal: collides() is false on each of its segments.
            if (o.apartOver(parkedBox, 0.0, end))
                continue;
            for (std::size_t k = 1; k < w.size(); ++k)
                if (collides(parkedHere, w[k - 1].t, w[k].t, o))
                    goalFreeFrom = std::max(goalFreeFrom, w[k].t);
        }
        const double deadline =
            std::max(lastArrival, goalFreeFrom) + 2.0 * lattice.costToGo()[start] / robot.maxSpeed + horizon_;
        // Steps and heuristics go into 32 bits of the queue's key (below): a longer search is
        // refused by name (checked as doubles, before any cast).
        constexpr double stepLimit = 2147483648.0; // 2^31
        auto tooLong = [&]
        {
            failure_ = who + ": its search would span more than 2^31 time steps of " + formatFixed(timeStep_, 3) +
                       " (until t = " + formatFixed(deadline, 1) + "); raise time_step or lower horizon";
            return false;
        };
        if (!(std::ceil(deadline / timeStep_) < stepLimit))
            return tooLong();
        const auto lastStep = static_cast<long>(std::ceil(deadline / timeStep_));
        const auto goalFreeStep = static_cast<long>(std::ceil(goalFreeFrom / timeStep_ - roundingSlack));

        // Flat out-edges with their durations in steps (rounded up, so no edge is driven faster
        // than the robot's maximum speed), and the static checks, cached per edge and per vertex.
        std::vector<std::size_t> firstOut(nv + 1, 0);
        std::vector<std::size_t> target;
        std::vector<long> steps;
        target.reserve(boost::num_edges(g));
        steps.reserve(boost::num_edges(g));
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
        // Each motion's end pose in the narrow phase, per edge and per vertex (waits), made on first
        // use (x NaN until then): every window of positive length ends there.
        std::vector<Pose> edgeEnd(target.size(), {std::nan(""), 0.0, 0.0}), waitEnd(nv, {std::nan(""), 0.0, 0.0});
        // The waiting starts that may be near some motion of this lattice: every motion's swept box
        // lies inside the box around the vertices grown by the reach, so a start apart from that
        // box is apart from each of them (apartOver true: collides() would answer false).
        constexpr double inf = std::numeric_limits<double>::infinity();
        Reservation::Box around{inf, inf, -inf, -inf};
        for (std::size_t v = 0; v < nv; ++v)
        {
            const Pose &p = g[v].pose;
            around = {std::min(around.loX, p.x - reach), std::min(around.loY, p.y - reach),
                      std::max(around.hiX, p.x + reach), std::max(around.hiY, p.y + reach)};
        }
        std::vector<const Reservation *> nearStarts;
        for (const Reservation &o : standing)
            if (!o.apartOver(around, 0.0, 1.0))
                nearStarts.push_back(&o);
        auto staticFree = [&](const FootprintMotion &m, const Pose &end, std::int8_t &cached)
        {
            if (cached < 0)
            {
                cached = 1;
                const Reservation::Box swept = Reservation::sweptBox(m, reach);
                std::optional<Window> window; // made for the first start near enough
                for (const Reservation *o : nearStarts)
                    if (!o->apartOver(swept, 0.0, 1.0) &&
                        collidesNarrow(window ? *window : window.emplace(m, reach, end, 0.0, 1.0), *o))
                    {
                        cached = 0;
                        break;
                    }
            }
            return cached == 1;
        };
        // Only the robots the broad phase lists near the motion (the others are apart: collides()
        // would answer false for them).
        auto dynamicFree = [&](const FootprintMotion &m, const Pose &end, long k0, long k1)
        {
            const double t0 = static_cast<double>(k0) * timeStep_, t1 = static_cast<double>(k1) * timeStep_;
            std::optional<Window> window; // made for the first robot near enough: most motions meet none
            return !reserved.anyNear(
                Reservation::sweptBox(m, reach), t0, t1,
                [&](std::size_t j) {
                    return collidesNarrow(window ? *window : window.emplace(m, reach, end, t0, t1, k0, k1), moving[j]);
                });
        };
        // Steps to the goal at full speed, per vertex (once, not per push); -1 where the goal
        // cannot be reached, as no path through such a vertex arrives: it is never pushed.
        std::vector<long> stepsToGo(nv, -1);
        for (std::size_t v = 0; v < nv; ++v)
            if (lattice.costToGo()[v] < LatticeRoadmap::unreachable)
            {
                const double steps = std::ceil(lattice.costToGo()[v] / stepLength - roundingSlack);
                if (!(steps < stepLimit))
                    return tooLong();
                stepsToGo[v] = static_cast<long>(steps);
            }
        auto heuristic = [&](std::size_t v, long k) { return std::max(stepsToGo[v], goalFreeStep - k); };

        // Time-expanded A* over (vertex, step), minimizing the arrival step. The motion into a node
        // is checked when the node is popped, not when it is pushed (lazy): nodes never popped, or
        // popped when their (vertex, step) is closed, need none (on cross-24 fewer than half of
        // the pushed nodes are checked). The plan is the one eager checks give: a node that fails
        // its check is dropped unclosed, and the others keep their relative order in the queue
        // (f, -k, then push order), so the same nodes are popped and closed in the same order.
        using Node = Reserved::SearchNode;
        std::vector<Node> &nodes = reserved.searchNodes;
        nodes.clear();
        // Ordered by f, then deeper first (-k), then push order (the node's index): lastStep - k
        // (< 2^31 by the refusal above) and the index (< 2^32, refused beyond) packed in one key.
        auto &open = reserved.searchQueue;
        open.clear();
        // One bit per (vertex, step): clearing it was a noticeable part of a robot's search.
        const auto stepsPerVertex = static_cast<std::size_t>(lastStep + 1);
        std::vector<std::uint64_t> closedBits((nv * stepsPerVertex + 63) / 64, 0);
        auto closed = [&](std::size_t v, long k)
        {
            const std::size_t bit = v * stepsPerVertex + static_cast<std::size_t>(k);
            return (closedBits[bit / 64] >> (bit % 64) & 1u) != 0;
        };
        auto close = [&](std::size_t v, long k)
        {
            const std::size_t bit = v * stepsPerVertex + static_cast<std::size_t>(k);
            closedBits[bit / 64] |= std::uint64_t{1} << (bit % 64);
        };
        auto push = [&](std::size_t v, long k, long parent, long edge)
        {
            if (stepsToGo[v] < 0)
                return;
            if (nodes.size() > std::numeric_limits<std::uint32_t>::max())
                throw PlanningError("PP: more than 2^32 search nodes for " + who);
            nodes.push_back({v, k, parent, edge});
            open.push(static_cast<std::size_t>(k + heuristic(v, k)),
                      static_cast<std::uint64_t>(lastStep - k) << 32 | static_cast<std::uint64_t>(nodes.size() - 1));
        };
        // The checks the motion into `node` needs (eager A* made them before the push).
        auto reachable = [&](const Node &node)
        {
            if (node.parent < 0)
                return true;
            const Node &from = nodes[static_cast<std::size_t>(node.parent)];
            const Pose here = g[from.v].pose;
            const FootprintMotion m{here, g[node.v].pose, robot.length, robot.width};
            const bool waits = node.edge < 0;
            std::int8_t &cached = waits ? waitStatic[from.v] : edgeStatic[static_cast<std::size_t>(node.edge)];
            Pose &end = waits ? waitEnd[from.v] : edgeEnd[static_cast<std::size_t>(node.edge)];
            if (std::isnan(end.x))
                end = Window::endOf(m, 0.0, 1.0);
            return staticFree(m, end, cached) && dynamicFree(m, end, from.k, node.k);
        };
        const Pose startPose = g[start].pose;
        const FootprintMotion startWait{startPose, startPose, robot.length, robot.width};
        if (!staticFree(startWait, Window::endOf(startWait, 0.0, 1.0), waitStatic[start]))
        {
            failure_ = who + ": its start overlaps the start of a robot planned after it";
            return false;
        }
        push(start, 0, -1, -1);
        long found = -1;
        std::size_t expansions = 0;
        while (!open.empty())
        {
            if ((++expansions & 255u) == 0 && ptc())
            {
                failure_ = "time limit reached while planning " + who;
                return false;
            }
            const std::size_t n = open.pop() & 0xffffffffu;
            const Node node = nodes[n];
            if (closed(node.v, node.k) || !reachable(node))
                continue;
            close(node.v, node.k);
            if (node.v == goal && node.k >= goalFreeStep)
            {
                found = static_cast<long>(n);
                break;
            }
            if (node.k + 1 <= lastStep)
                push(node.v, node.k + 1, static_cast<long>(n), -1);
            for (std::size_t e = firstOut[node.v]; e < firstOut[node.v + 1]; ++e)
            {
                const long k1 = node.k + steps[e];
                if (k1 > lastStep || closed(target[e], k1))
                    continue;
                push(target[e], k1, static_cast<long>(n), static_cast<long>(e));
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

    ob::PlannerStatus PrioritizedPlanner::solveTrajectories(const ob::PlannerTerminationCondition &ptc)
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
        // The broad phase buckets time by 8 steps (a few edges of a robot).
        const double bucketWidth = 8.0 * timeStep_;
        Reserved reserved;
        for (std::size_t j : priorities_)
        {
            const RobotSpec &o = scenario_.robots[j];
            RobotTrajectory parked;
            parked.id = o.id;
            parked.waypoints = {{0.0, o.start}};
            reserved.standing.emplace_back(std::move(parked), o.length, o.width, j, bucketWidth);
        }
        for (std::size_t rank = 0; rank < n; ++rank)
        {
            if (!planRobot(rank, reserved, ptc))
            {
                failedRobot_ = static_cast<long>(priorities_[rank]);
                OMPL_INFORM("%s: %s", getName().c_str(), failure_.c_str());
                return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
            }
            ++planned_;
            const std::size_t j = priorities_[rank];
            Reservation planned(trajectories_[j], scenario_.robots[j].length, scenario_.robots[j].width, j,
                                bucketWidth);
            planned.tableSteps(timeStep_);
            reserved.addMoving(std::move(planned));
        }
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    catch (...) // an exception must not leave solve() (PlannerFailure.h)
    {
        return crashed(getName());
    }

    ob::PlannerStatus PrioritizedPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    try
    {
        if (const ob::PlannerStatus status = solveTrajectories(ptc); status != ob::PlannerStatus::EXACT_SOLUTION)
            return status;
        finalRunsTightened_ = 0;
        if (fullSpeedFinalRuns_)
        {
            ValidationReport report = validateTrajectories(scenario_, trajectories_);
            if (report.valid)
                finalRunsTightened_ =
                    tightenFinalRuns(scenario_, Objective{ObjectiveKind::Flowtime}, 0.0, trajectories_, report);
        }

        // The composite path: every robot's pose at every waypoint time of any robot. Within two
        // consecutive times every robot moves linearly, so the composite steps are the same motion.
        const CompositePoses steps = compositePoses(trajectories_);
        auto path = sharedCompositePath(si_, steps);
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
        if (fullSpeedFinalRuns_)
            data.properties["final runs tightened INTEGER"] = std::to_string(finalRunsTightened_);
        data.properties["failed robot INTEGER"] = std::to_string(failedRobot_);
    }
} // namespace junction::planners
