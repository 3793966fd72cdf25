#include "junction/planners/DrrtStar.h"

#include "junction/planners/CentralizedProblem.h"
#include "junction/planners/PrioritizedPlanner.h"
#include "junction/planners/StateSpaces.h"
#include "junction/planners/lattice/TimedPlanPath.h"
#include "junction/planners/scenario/PlanningError.h"
#include "junction/planners/scenario/Retiming.h"
#include "junction/planners/scenario/Validator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <sstream>
#include <stdexcept>

namespace junction::planners
{
    namespace ob = ompl::base;

    namespace
    {
        constexpr double costTolerance = 1e-9;

        std::uint64_t hashVertex(const std::uint32_t *v, std::size_t n)
        {
            std::uint64_t h = 0xcbf29ce484222325ULL;
            for (std::size_t i = 0; i < n; ++i)
                h = (h ^ v[i]) * 0x100000001b3ULL;
            return h;
        }

        /** OMPL's range suggestion "lo:step:hi" (twenty steps for reals), or "0,1", of a knob. */
        std::string omplSuggestion(const ParamSpec &spec)
        {
            if (spec.type == ParamType::Boolean)
                return "0,1";
            if (spec.type == ParamType::Integer)
                return std::to_string(std::llround(spec.lower)) + ":1:" + std::to_string(std::llround(spec.upper));
            std::ostringstream out;
            out << spec.lower << ":" << (spec.upper - spec.lower) / 20.0 << ":" << spec.upper;
            return out.str();
        }

        const ParamSpec &knob(const ParamSet &knobs, const std::string &name)
        {
            for (const ParamSpec &spec : knobs.specs())
                if (spec.name == name)
                    return spec;
            throw PlanningError("dRRT*: no knob " + name);
        }
    } // namespace

    ParamSet DrrtStar::parameters()
    {
        ParamSet p("dRRT*");
        p.declareInteger("iterations", 2000, 1, 100000000,
                         "iteration budget of one solve; each iteration is one expansion attempt");
        p.declareReal("goal_bias", 0.2, 0.0, 1.0, "probability of a greedy expansion towards the goal");
        p.declareBoolean("fast_waiting", true, "fast-dRRT: robots in conflict wait instead of dropping the expansion");
        p.declareReal("max_step", defaultMaxStep, 0.001, 1.0,
                      "largest displacement of a footprint point between collision-check samples");
        p.declareChoice("objective", "length", Objective::names(),
                        "what a plan minimizes: sum of path lengths, or a time measure (docs/planning.md)");
        p.declareReal("w", 0.0, 0.0, 1000.0, "weight of the flowtime in objective=weighted (length + w * flowtime)");
        p.declareChoice("seed", "auto", {"auto", "none", "pp"},
                        "first incumbent: prioritized planning on the same lattices (pp, never worse than it), none, "
                        "or auto: pp for the time objectives, none for length (the paper's protocol)");
        return p;
    }

    DrrtStar::DrrtStar(const ob::SpaceInformationPtr &si, Lattices roadmaps, std::vector<RobotSpec> robots)
      : ob::Planner(si, "dRRT*")
      , roadmaps_(std::move(roadmaps))
      , robots_(std::move(robots))
      , robotCount_(roadmaps_.size())
      , positions_(robotCount_)
      , bestCost_(std::numeric_limits<double>::infinity())
    {
        if (robots_.size() != robotCount_ || robotCount_ == 0)
            throw PlanningError("dRRT*: needs one roadmap per robot and at least one robot");
        const auto *compound = si->getStateSpace()->as<ob::CompoundStateSpace>();
        if (!si->getStateSpace()->isCompound() || compound->getSubspaceCount() != robotCount_)
            throw PlanningError("dRRT*: the state space must be a compound of one SE2 space per robot");
        motions_.resize(robotCount_);
        specs_.optimizingPaths = true;
        specs_.directed = true;
        specs_.approximateSolutions = false;
        const ParamSet knobs = parameters();
        iterations_ = static_cast<unsigned int>(knobs.integer("iterations"));
        setGoalBias(knobs.real("goal_bias"));
        fastWaiting_ = knobs.boolean("fast_waiting");
        setMaxStep(knobs.real("max_step"));
        objective_ = Objective::parse(knobs.choice("objective"), knobs.real("w"));
        setSeedPlanner(knobs.choice("seed"));
        declareParam<unsigned int>("iterations", this, &DrrtStar::setIterations, &DrrtStar::getIterations,
                                   omplSuggestion(knob(knobs, "iterations")));
        declareParam<double>("goal_bias", this, &DrrtStar::setGoalBias, &DrrtStar::getGoalBias,
                             omplSuggestion(knob(knobs, "goal_bias")));
        declareParam<bool>("fast_waiting", this, &DrrtStar::setFastWaiting, &DrrtStar::getFastWaiting,
                           omplSuggestion(knob(knobs, "fast_waiting")));
        declareParam<double>("max_step", this, &DrrtStar::setMaxStep, &DrrtStar::getMaxStep,
                             omplSuggestion(knob(knobs, "max_step")));
        std::string objectives;
        for (const std::string &name : Objective::names())
            objectives += (objectives.empty() ? "" : ",") + name;
        declareParam<std::string>("objective", this, &DrrtStar::setObjective, &DrrtStar::getObjective, objectives);
        // A suggestion with a decimal point: the planner registry then offers w as a real.
        declareParam<double>("w", this, &DrrtStar::setWeight, &DrrtStar::getWeight, "0.0:0.5:1000.0");
        std::string seeds;
        for (const std::string &name : knob(knobs, "seed").choices)
            seeds += (seeds.empty() ? "" : ",") + name;
        declareParam<std::string>("seed", this, &DrrtStar::setSeedPlanner, &DrrtStar::getSeedPlanner, seeds);
        addPlannerProgressProperty("best cost REAL",
                                   [this]
                                   {
                                       std::ostringstream out;
                                       out << bestCost();
                                       return out.str();
                                   });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterationsDone()); });
    }

    DrrtStar::~DrrtStar()
    {
        for (ob::State *s : dataStates_)
            si_->freeState(s);
    }

    void DrrtStar::setGoalBias(double bias)
    {
        static const ParamSpec range = knob(parameters(), "goal_bias");
        if (!(bias >= range.lower && bias <= range.upper))
            throw PlanningError("dRRT*: goal_bias must be " + range.allowed());
        goalBias_ = bias;
    }

    void DrrtStar::setMaxStep(double maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("dRRT*: max_step must be positive");
        maxStep_ = maxStep;
        if (roadmap_)
            roadmap_->setMaxStep(maxStep); // drops the conflict cache
    }

    void DrrtStar::setObjective(const std::string &name)
    {
        objective_ = Objective::parse(name, objective_.weight);
    }

    void DrrtStar::setWeight(double w)
    {
        objective_ = Objective::parse(objective_.name(), w);
    }

    void DrrtStar::setSeedPlanner(const std::string &name)
    {
        static const ParamSpec seed = knob(parameters(), "seed"); // the choices declared once
        if (std::find(seed.choices.begin(), seed.choices.end(), name) == seed.choices.end())
            throw PlanningError("dRRT*: unknown seed '" + name + "', expected " + seed.allowed());
        seedPlanner_ = name;
    }

    bool DrrtStar::seedsWithPrioritized() const
    {
        return seedPlanner_ == "pp" || (seedPlanner_ == "auto" && objective_.timed());
    }

    const CompositeConflicts::Stats &DrrtStar::conflictStats() const
    {
        static const CompositeConflicts::Stats none;
        return roadmap_ ? roadmap_->conflictStats() : none;
    }

    void DrrtStar::setup()
    {
        ob::Planner::setup();
        if (!roadmap_) // the lattices do not change; the conflict cache is kept across solves
            roadmap_ = std::make_unique<CompositeRoadmap>(roadmaps_, robots_, maxStep_);
    }

    void DrrtStar::clear()
    {
        ob::Planner::clear();
        resetTree();
    }

    void DrrtStar::resetTree()
    {
        vertices_.clear();
        positions_.clear();
        parent_.clear();
        cost_.clear();
        heuristic_.clear();
        children_.clear();
        index_.clear();
        byVertex_.assign(robotCount_, {});
        for (std::size_t i = 0; i < robotCount_ && roadmap_; ++i)
            byVertex_[i].assign(graph(i).position.size(), {});
        goalNode_ = -1;
        firstSolutionIteration_ = 0;
        firstSolutionCost_ = std::numeric_limits<double>::infinity();
        solution_.clear();
        executed_.clear();
        executedCost_ = std::numeric_limits<double>::infinity();
        candidateTreeCost_ = std::numeric_limits<double>::infinity();
        lastCandidateLost_ = true;
        retimingMemo_ = RetimingMemo(); // its tables grow with the solve; not kept across solves
        bestIsSeedPlan_ = false;
        seedOutcome_ = {};
        bestCost_ = std::numeric_limits<double>::infinity();
        iterationsDone_ = 0;
        progress_ = {};
    }

    void DrrtStar::computeGoalDependencies()
    {
        // Robot i must pass robot j's goal before j parks there when i's shortest path in G_i
        // collides with j standing at its goal (the priority digraph of dRRT's local connector).
        mustPrecede_.assign(robotCount_, {});
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            std::vector<std::uint32_t> path;
            std::uint32_t at = graph(i).start;
            while (at != graph(i).goal)
            {
                const std::uint32_t next = greedyTarget(i, at);
                std::uint32_t motion;
                double length;
                if (next == at || !roadmap_->motionBetween(i, at, next, motion, length))
                    break;
                path.push_back(motion);
                at = next;
            }
            // The box around the boxes of the path's motions: a goal whose box is apart from it is
            // apart from each of them, which conflict() would reject (broad phase, nothing cached).
            CompositeConflicts &conflicts = roadmap_->conflicts();
            CompositeConflicts::SweptBox around{
                std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
            for (std::uint32_t motion : path)
            {
                const CompositeConflicts::SweptBox &b = conflicts.box(i, motion);
                around = {std::min(around.loX, b.loX), std::min(around.loY, b.loY), std::max(around.hiX, b.hiX),
                          std::max(around.hiY, b.hiY)};
            }
            for (std::size_t j = 0; j < robotCount_; ++j)
            {
                const std::uint32_t parked = roadmap_->waitMotion(j, graph(j).goal);
                if (j == i || CompositeConflicts::apart(around, conflicts.box(j, parked)))
                    continue;
                for (std::uint32_t motion : path)
                    if (roadmap_->conflict(i, motion, j, parked))
                    {
                        mustPrecede_[j].push_back(static_cast<std::uint32_t>(i));
                        break;
                    }
            }
        }
        blockedBy_.assign(robotCount_, 0);
        for (std::size_t j = 0; j < robotCount_; ++j)
            for (std::uint32_t i : mustPrecede_[j])
                ++blockedBy_[i];
    }

    void DrrtStar::drawPriority()
    {
        // A random order that ranks every robot above the robots whose goals it must pass
        // (Kahn's algorithm with random choices; robots on a cycle of the digraph are ranked at random).
        // Ranking j frees the robots of mustPrecede_[j]. The robots ready to rank (unranked, none
        // left to rank below) are kept in index order as ranks are drawn, instead of found again by a
        // scan per rank: the same lists, so the same draws. This runs at every expansion that is not
        // greedy; its scans were a twentieth of a makespan evaluation on cross-24.
        priority_.assign(robotCount_, 0);
        blocking_ = blockedBy_; // robots j still to rank below i
        ranked_.assign(robotCount_, 0);
        ready_.clear();
        for (std::uint32_t r = 0; r < robotCount_; ++r)
            if (blockedBy_[r] == 0)
                ready_.push_back(r);
        for (std::uint32_t rank = 0; rank < robotCount_; ++rank)
        {
            std::vector<std::uint32_t> *from = &ready_;
            if (ready_.empty()) // a cycle: take any unranked robot
            {
                unranked_.clear();
                for (std::uint32_t r = 0; r < robotCount_; ++r)
                    if (!ranked_[r])
                        unranked_.push_back(r);
                from = &unranked_;
            }
            const auto at = static_cast<std::ptrdiff_t>(rng_->index(from->size()));
            const std::uint32_t r = (*from)[static_cast<std::size_t>(at)];
            if (from == &ready_)
                ready_.erase(ready_.begin() + at);
            ranked_[r] = 1;
            priority_[r] = rank; // low ranks lose conflicts
            for (std::uint32_t i : mustPrecede_[r])
                if (blocking_[i] > 0 && --blocking_[i] == 0 && !ranked_[i])
                    ready_.insert(std::upper_bound(ready_.begin(), ready_.end(), i), i);
        }
    }

    bool DrrtStar::resolveConflicts(const std::uint32_t *from, std::vector<std::uint32_t> &to, bool sidestep)
    {
        std::vector<std::uint32_t> motions(robotCount_);
        if (roadmap_->stepCost(from, to.data(), motions) < 0.0)
            return false;
        // A robot that loses a conflict (the lower priority of two moving robots, or the moving one
        // against a standing one) takes its next-best edge towards the goal when sidestepping,
        // and waits when it has none left.
        std::vector<std::vector<std::pair<double, std::uint32_t>>> alternatives(robotCount_);
        std::vector<bool> listed(robotCount_, false);
        StepPairs pairs(roadmap_->conflicts(), motions.data());
        for (;;)
        {
            // The first conflicting pair in (i, j) order (StepPairs: the broad phase's pairs only).
            std::size_t loser = robotCount_, i, j;
            if (pairs.firstConflict(i, j))
            {
                const bool iMoves = to[i] != from[i];
                const bool jMoves = to[j] != from[j];
                if (!iMoves && !jMoves)
                    return false; // two robots standing still cannot be separated by waiting
                loser = !jMoves ? i : !iMoves ? j : (priority_[i] < priority_[j] ? i : j);
            }
            if (loser == robotCount_)
                break;
            const RobotGraph &rg = graph(loser);
            const std::uint32_t u = from[loser];
            auto &options = alternatives[loser];
            if (sidestep && !listed[loser])
            {
                listed[loser] = true;
                for (std::uint32_t k = rg.firstOut[u]; k < rg.firstOut[u + 1]; ++k)
                    if (rg.out[k].target != to[loser] && rg.costToGo[rg.out[k].target] < LatticeRoadmap::unreachable)
                        options.emplace_back(rg.out[k].length + rg.costToGo[rg.out[k].target], k);
                std::sort(options.begin(), options.end(), std::greater<>()); // best at the back
            }
            if (!options.empty())
            {
                const OutMotion &next = rg.out[options.back().second];
                options.pop_back();
                to[loser] = next.target;
                motions[loser] = next.motion;
            }
            else
            {
                to[loser] = u;
                motions[loser] = roadmap_->waitMotion(loser, u);
            }
            pairs.changed(loser);
        }
        for (std::size_t i = 0; i < robotCount_; ++i)
            if (to[i] != from[i])
                return true;
        return false;
    }

    std::uint32_t DrrtStar::greedyTarget(std::size_t i, std::uint32_t u) const
    {
        // The first edge of a shortest path to the goal; at the goal the robot waits.
        const RobotGraph &rg = graph(i);
        std::uint32_t to = u;
        double best = LatticeRoadmap::unreachable;
        if (u == rg.goal)
            return to;
        for (std::uint32_t k = rg.firstOut[u]; k < rg.firstOut[u + 1]; ++k)
        {
            const double c = rg.out[k].length + rg.costToGo[rg.out[k].target];
            if (c < best)
            {
                best = c;
                to = rg.out[k].target;
            }
        }
        return to;
    }

    void DrrtStar::greedyTargets(const std::uint32_t *from, std::vector<std::uint32_t> &to) const
    {
        for (std::size_t i = 0; i < robotCount_; ++i)
            to[i] = greedyTarget(i, from[i]);
    }

    void DrrtStar::oracleTargets(const std::uint32_t *from, const std::vector<Vec2> &sample,
                                 std::vector<std::uint32_t> &to) const
    {
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            const RobotGraph &rg = graph(i);
            const std::uint32_t u = from[i];
            const Vec2 p = rg.position[u];
            const Vec2 d{sample[i].x - p.x, sample[i].y - p.y};
            to[i] = u; // wait when every neighbour leads away from the sample
            double bestCos = 0.0;
            const double dn = std::sqrt(d.x * d.x + d.y * d.y);
            if (dn == 0.0)
                continue;
            for (std::uint32_t k = rg.firstOut[u]; k < rg.firstOut[u + 1]; ++k)
            {
                const Vec2 q = rg.position[rg.out[k].target];
                const Vec2 e{q.x - p.x, q.y - p.y};
                const double en = std::sqrt(e.x * e.x + e.y * e.y);
                const double c = en > 0.0 ? (e.x * d.x + e.y * d.y) / (en * dn) : -1.0;
                if (c > bestCos)
                {
                    bestCos = c;
                    to[i] = rg.out[k].target;
                }
            }
        }
    }

    std::size_t DrrtStar::nearest(const std::vector<Vec2> &sample) const
    {
        return positions_.nearest(sample.data()); // squared composite distance (CompositeNearest.h)
    }

    double DrrtStar::heuristic(const std::uint32_t *v) const
    {
        return roadmap_->costToGo(v);
    }

    int DrrtStar::findNode(const std::uint32_t *v) const
    {
        const auto [first, last] = index_.equal_range(hashVertex(v, robotCount_));
        for (auto it = first; it != last; ++it)
            if (std::equal(v, v + robotCount_, node(it->second)))
                return static_cast<int>(it->second);
        return -1;
    }

    std::size_t DrrtStar::maxNodes(std::size_t robots)
    {
        // Twice the bytes of a node for the vectors' growth.
        return std::max<std::size_t>(1, maxTreeBytes / (2 * (nodeBytesPerRobot * robots + nodeBytesFixed)));
    }

    std::size_t DrrtStar::addNode(const std::uint32_t *v, int parent, double cost)
    {
        const std::size_t n = parent_.size();
        vertices_.insert(vertices_.end(), v, v + robotCount_);
        double toGoal = 0.0; // squared composite distance to the goal, as nearest() measures it
        position_.resize(robotCount_);
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            const Vec2 p = graph(i).position[v[i]];
            const Vec2 g = graph(i).position[graph(i).goal];
            position_[i] = p;
            toGoal += (p.x - g.x) * (p.x - g.x) + (p.y - g.y) * (p.y - g.y);
        }
        positions_.add(position_.data());
        if (n == 0 || toGoal < nearestToGoalDistance_)
        {
            nearestToGoal_ = n;
            nearestToGoalDistance_ = toGoal;
        }
        parent_.push_back(parent);
        cost_.push_back(cost);
        heuristic_.push_back(heuristic(v));
        children_.emplace_back();
        if (parent >= 0)
            children_[parent].push_back(static_cast<std::uint32_t>(n));
        index_.emplace(hashVertex(v, robotCount_), static_cast<std::uint32_t>(n));
        for (std::size_t i = 0; i < robotCount_; ++i)
            byVertex_[i][v[i]].push_back(static_cast<std::uint32_t>(n));
        updateProgress(n);
        return n;
    }

    void DrrtStar::reparent(std::size_t n, std::size_t parent, double cost)
    {
        auto &siblings = children_[parent_[n]];
        siblings.erase(std::find(siblings.begin(), siblings.end(), static_cast<std::uint32_t>(n)));
        children_[parent].push_back(static_cast<std::uint32_t>(n));
        parent_[n] = static_cast<int>(parent);
        const double delta = cost - cost_[n];
        std::vector<std::uint32_t> stack{static_cast<std::uint32_t>(n)};
        while (!stack.empty())
        {
            const std::uint32_t m = stack.back();
            stack.pop_back();
            cost_[m] += delta;
            stack.insert(stack.end(), children_[m].begin(), children_[m].end());
        }
    }

    void DrrtStar::updateProgress(std::size_t n)
    {
        const std::uint32_t *v = node(n);
        DrrtProgress p;
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            p.robotsAtGoal += v[i] == graph(i).goal ? 1 : 0;
            p.remainingArc += graph(i).remainingArc[v[i]];
            p.remainingCostToGo += graph(i).costToGo[v[i]];
        }
        if (n == 0 || p.remainingArc < progress_.remainingArc)
        {
            p.vertex.assign(v, v + robotCount_);
            progress_ = std::move(p);
        }
    }

    template <class Visit> void DrrtStar::forNeighbours(const std::uint32_t *v, bool predecessors, Visit visit) const
    {
        // Tree nodes that may be one step from (or to) v: those whose robot-r vertex is v_r or one of
        // its predecessors (successors), for the robot r with the fewest such nodes.
        std::size_t best = robotCount_, bestCount = std::numeric_limits<std::size_t>::max();
        for (std::size_t r = 0; r < robotCount_ && bestCount > 0; ++r)
        {
            const RobotGraph &rg = graph(r);
            std::size_t count = byVertex_[r][v[r]].size();
            if (predecessors)
                for (std::uint32_t k = rg.firstIn[v[r]]; k < rg.firstIn[v[r] + 1] && count < bestCount; ++k)
                    count += byVertex_[r][rg.in[k]].size();
            else
                for (std::uint32_t k = rg.firstOut[v[r]]; k < rg.firstOut[v[r] + 1] && count < bestCount; ++k)
                    count += byVertex_[r][rg.out[k].target].size();
            if (count < bestCount)
            {
                bestCount = count;
                best = r;
            }
        }
        const RobotGraph &rg = graph(best);
        for (std::uint32_t n : byVertex_[best][v[best]])
            visit(n);
        if (predecessors)
            for (std::uint32_t k = rg.firstIn[v[best]]; k < rg.firstIn[v[best] + 1]; ++k)
                for (std::uint32_t n : byVertex_[best][rg.in[k]])
                    visit(n);
        else
            for (std::uint32_t k = rg.firstOut[v[best]]; k < rg.firstOut[v[best] + 1]; ++k)
                for (std::uint32_t n : byVertex_[best][rg.out[k].target])
                    visit(n);
    }

    int DrrtStar::connect(std::size_t source, const std::vector<std::uint32_t> &to)
    {
        const double h = heuristic(to.data());
        if (!(h < LatticeRoadmap::unreachable))
            return -1;
        // Choose parent: the cheapest tree neighbour with a free step; the source's step is free.
        const int existing = findNode(to.data());
        double newCost = cost_[source] + roadmap_->stepCost(node(source), to.data(), motions_);
        std::size_t bestParent = source;
        candidates_.clear();
        forNeighbours(to.data(), true,
                      [&](std::uint32_t n)
                      {
                          if (n == source || static_cast<int>(n) == existing || !roadmap_->adjacent(node(n), to.data()))
                              return;
                          const double c = cost_[n] + roadmap_->stepCost(node(n), to.data(), motions_);
                          if (c < newCost - costTolerance)
                              candidates_.emplace_back(c, n);
                      });
        std::sort(candidates_.begin(), candidates_.end());
        for (const auto &[c, n] : candidates_)
        {
            roadmap_->stepCost(node(n), to.data(), motions_);
            if (roadmap_->stepFree(motions_))
            {
                newCost = c;
                bestParent = n;
                break;
            }
        }

        std::size_t added;
        if (existing >= 0)
        {
            if (!(newCost < cost_[existing] - costTolerance))
                return -1;
            reparent(static_cast<std::size_t>(existing), bestParent, newCost);
            added = static_cast<std::size_t>(existing);
        }
        else
        {
            if (newCost + h >= bestCost_.load() - costTolerance)
                return -1; // cannot improve on the incumbent
            added = addNode(to.data(), static_cast<int>(bestParent), newCost);
        }

        // Rewire: tree neighbours reachable from the new node more cheaply through it.
        candidates_.clear();
        forNeighbours(node(added), false,
                      [&](std::uint32_t n)
                      {
                          if (n != added && roadmap_->adjacent(node(added), node(n)))
                              candidates_.emplace_back(0.0, n);
                      });
        for (const auto &[unused, n] : candidates_)
        {
            const double c = cost_[added] + roadmap_->stepCost(node(added), node(n), motions_);
            if (c < cost_[n] - costTolerance && roadmap_->stepFree(motions_))
                reparent(n, added, c);
        }
        return static_cast<int>(added);
    }

    ob::PlannerStatus DrrtStar::solve(const ob::PlannerTerminationCondition &ptc)
    try
    {
        checkValidity();
        failure_.clear();
        // A lattice starts and ends at its robot's start and goal poses (LatticeRoadmap.h).
        std::vector<Pose> starts, goals;
        for (const auto &r : roadmaps_)
        {
            starts.push_back(r->vertex(r->start()).pose);
            goals.push_back(r->vertex(r->goal()).pose);
        }
        if (const auto refused = checkScenarioEnds(*this, pis_.nextStart(), starts, goals))
            return *refused;

        roadmap_->setObjective(objective_);
        resetTree();
        Rng rng(seed_);
        rng_ = &rng;

        CompositeVertex root(robotCount_), goalVertex(robotCount_);
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            root[i] = graph(i).start;
            goalVertex[i] = graph(i).goal;
        }
        computeGoalDependencies();
        lowerBound_ = heuristic(root.data());
        addNode(root.data(), -1, 0.0);
        if (!(lowerBound_ < LatticeRoadmap::unreachable))
        {
            rng_ = nullptr;
            return ob::PlannerStatus::ABORT; // some robot's lattice does not connect start and goal
        }
        freeFlow_ = 0.0;
        for (std::size_t i = 0; i < robotCount_; ++i)
            freeFlow_ += graph(i).costToGo[graph(i).start] / graph(i).speed;
        if (seedsWithPrioritized())
            seedWithPrioritized(ptc);
        // The executed value of the incumbent in the terms of lowerBound_ (delay: flowtime).
        const double boundOffset = objective_.kind == ObjectiveKind::Delay ? freeFlow_ : 0.0;
        // The lower bound reached, by the tree's goal path or the executed incumbent: optimal on
        // these roadmaps. Asked after every node added and after the seed: a seed at the bound
        // admits no node that improves on it, so the search would never ask again (on paper-1
        // every seeded search ran its whole budget, 500 iterations, for the 12 unseeded).
        auto atBound = [&]
        {
            return bestCost_.load() <= lowerBound_ + costTolerance ||
                   executedCost_ + boundOffset <= lowerBound_ + costTolerance;
        };

        std::vector<std::uint32_t> to(robotCount_);
        std::vector<Vec2> sample(robotCount_);
        int continueFrom = -1;
        unsigned int it = 0;
        const std::size_t nodeBound =
            nodeBound_ > 0 ? std::min(nodeBound_, maxNodes(robotCount_)) : maxNodes(robotCount_);
        for (const bool seedAtBound = atBound(); !seedAtBound && it < iterations_ && !ptc && parent_.size() < nodeBound;
             ++it)
        {
            iterationsDone_ = it + 1;
            // Expansion: greedy along the cost-to-go after a step that lowered H (informed
            // expansion, keeping the chain's robot priority), or with probability goal_bias from
            // the node nearest to the goal; otherwise the direction oracle towards a random
            // composite sample.
            std::size_t source;
            bool greedy = true;
            if (continueFrom >= 0)
                source = static_cast<std::size_t>(continueFrom);
            else if (rng.uniform() < goalBias_)
            {
                source = nearestToGoal_;
                drawPriority();
            }
            else
            {
                for (std::size_t i = 0; i < robotCount_; ++i)
                    sample[i] = {rng.uniform(graph(i).lo.x, graph(i).hi.x), rng.uniform(graph(i).lo.y, graph(i).hi.y)};
                source = nearest(sample);
                drawPriority();
                greedy = false;
            }
            continueFrom = -1;
            const CompositeVertex from(node(source), node(source) + robotCount_);
            if (greedy)
            {
                greedyTargets(from.data(), to);
                // Do not park on a goal that a robot still to arrive has to pass.
                for (std::size_t j = 0; j < robotCount_; ++j)
                    if (to[j] == graph(j).goal && from[j] != to[j])
                        for (std::uint32_t i : mustPrecede_[j])
                            if (from[i] != graph(i).goal)
                                to[j] = from[j];
            }
            else
                oracleTargets(from.data(), sample, to);
            if (fastWaiting_)
            {
                if (!resolveConflicts(from.data(), to, greedy))
                    continue;
            }
            else if (std::equal(to.begin(), to.end(), from.begin()) ||
                     roadmap_->stepCost(from.data(), to.data(), motions_) < 0.0 || !roadmap_->stepFree(motions_))
                continue;
            const int added = connect(source, to);
            if (added < 0)
                continue;
            if (goalNode_ < 0 && std::equal(to.begin(), to.end(), goalVertex.begin()))
            {
                goalNode_ = added;
                firstSolutionIteration_ = it + 1;
                firstSolutionCost_ = cost_[added];
            }
            if (goalNode_ >= 0)
                bestCost_ = cost_[goalNode_];
            if (goalNode_ >= 0 && objective_.timed() && cost_[goalNode_] < candidateTreeCost_ - costTolerance)
                offerCandidate(pathTo(goalNode_));
            if (heuristic_[added] < heuristic_[source] - costTolerance)
                continueFrom = added;
            if (atBound())
            {
                ++it;
                break;
            }
        }
        iterationsDone_ = it;
        rng_ = nullptr;
        if (parent_.size() >= nodeBound)
        {
            // The memory bound ends the search as the iteration budget would, with what was found.
            failure_ = "the tree reached its memory bound of " + std::to_string(nodeBound) + " nodes for " +
                       std::to_string(robotCount_) + " robots after " + std::to_string(it) + " iterations";
            OMPL_WARN("%s: %s", getName().c_str(), failure_.c_str());
        }
        // length: the tree's goal path is its best (its cost only falls), unless the seed's plan is
        // shorter. Time objectives kept their best retimed candidate all along.
        if (!objective_.timed() && goalNode_ >= 0 && cost_[goalNode_] < executedCost_ - costTolerance)
        {
            extractSolution();
            executed_.clear();
            executedCost_ = cost_[goalNode_];
            bestIsSeedPlan_ = false;
        }
        if (solution_.empty() && executed_.empty())
            return ob::PlannerStatus::TIMEOUT;

        if (!recordsPath_)
            return ob::PlannerStatus::EXACT_SOLUTION;
        CompositePoses steps;
        if (!executed_.empty())                // time objectives: retimed, each robot at its own speed within the
            steps = compositePoses(executed_); // plan's order; a state at every event time of any robot
        else
            steps = posesOf(solution_);
        // Each state is made in place (the path owns and frees it): append would clone one, and
        // a retimed plan has a state at every event time of any robot.
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        path->getStates().reserve(steps.size());
        for (const auto &poses : steps)
        {
            ob::State *state = si_->allocState();
            path->getStates().push_back(state);
            for (std::size_t i = 0; i < robotCount_; ++i)
                setRobotPose(state, i, poses[i]);
        }
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    catch (...) // an exception must not leave solve() (PlannerFailure.h)
    {
        rng_ = nullptr; // pointed into the unwound frame
        return crashed(getName());
    }

    void DrrtStar::extractSolution()
    {
        solution_ = pathTo(goalNode_);
    }

    std::vector<CompositeVertex> DrrtStar::pathTo(int n) const
    {
        std::vector<CompositeVertex> path;
        for (; n >= 0; n = parent_[n])
            path.emplace_back(node(n), node(n) + robotCount_);
        std::reverse(path.begin(), path.end());
        return path;
    }

    CompositePoses DrrtStar::posesOf(const std::vector<CompositeVertex> &path) const
    {
        CompositePoses steps;
        for (const CompositeVertex &v : path)
        {
            std::vector<Pose> poses(robotCount_);
            for (std::size_t i = 0; i < robotCount_; ++i)
                poses[i] = roadmaps_[i]->vertex(v[i]).pose;
            steps.push_back(std::move(poses));
        }
        return steps;
    }

    void DrrtStar::offerCandidate(std::vector<CompositeVertex> path)
    {
        candidateTreeCost_ = cost_[goalNode_];
        // No execution beats every robot driving its own path at top speed without waiting: when
        // even that cannot beat the incumbent, the retiming is not needed.
        const CompositePoses steps = posesOf(path);
        ValidationReport bound;
        for (std::size_t i = 0; i < robotCount_; ++i)
        {
            double length = 0.0;
            for (std::size_t k = 1; k < steps.size(); ++k)
                length += std::hypot(steps[k][i].x - steps[k - 1][i].x, steps[k][i].y - steps[k - 1][i].y);
            bound.totalLength += length;
            bound.makespan = std::max(bound.makespan, length / robots_[i].maxSpeed);
            bound.flowtime += length / robots_[i].maxSpeed;
        }
        if (!(objective_.value(bound, freeFlow_) < executedCost_ - costTolerance))
            return;
        // A tighter bound, from the orders of the retiming that need no sweeps: it skips most
        // candidates that lose to a kept PP plan (the seed's own path first). Tried only against
        // PP's plan (a retimed incumbent is too close to the next candidates for the bound to part
        // them: on paper-5 unseeded it parted none of 63) and after a candidate that lost, as it
        // only costs when the candidates win. The margin is far above its rounding.
        if (lastCandidateLost_ && bestIsSeedPlan_ && std::isfinite(executedCost_))
        {
            ValidationReport lower;
            lower.totalLength = bound.totalLength;
            for (const double arrival : retimedArrivalBounds(robots_, steps, maxStep_, &retimingMemo_))
            {
                lower.makespan = std::max(lower.makespan, arrival);
                lower.flowtime += arrival;
            }
            const double value = objective_.value(lower, freeFlow_);
            if (!(value - 1e-6 * (1.0 + std::abs(value) + lower.flowtime) < executedCost_ - costTolerance))
                return;
        }
        std::vector<RobotTrajectory> executed = retimeTrajectories(robots_, steps, maxStep_, &retimingMemo_);
        const double cost = objective_.value(executed, freeFlow_);
        lastCandidateLost_ = !(cost < executedCost_ - costTolerance);
        if (lastCandidateLost_)
            return;
        solution_ = std::move(path);
        executed_ = std::move(executed);
        executedCost_ = cost;
        bestIsSeedPlan_ = false;
    }

    void DrrtStar::seedWithPrioritized(const ob::PlannerTerminationCondition &ptc)
    {
        const auto started = std::chrono::steady_clock::now();
        DrrtSeedOutcome &seed = seedOutcome_;
        seed.ran = true;
        auto finish = [&](std::string failure)
        {
            seed.failure = std::move(failure);
            seed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        };
        // PP on these very lattices (its own parameters at their defaults, the same resolution),
        // on a problem definition of its own so that its path does not count as dRRT*'s.
        Scenario scenario;
        scenario.name = "dRRT* seed";
        scenario.robots = robots_;
        PrioritizedPlanner pp(si_, std::move(scenario), roadmaps_);
        pp.setMaxStep(maxStep_);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
        pdef->addStartState(pdef_->getStartState(0));
        pdef->setGoal(pdef_->getGoal());
        pp.setProblemDefinition(pdef);
        pp.setup();
        if (pp.solveTrajectories(ptc) != ob::PlannerStatus::EXACT_SOLUTION)
            return finish("PP: " + pp.failure());
        seed.solved = true;
        executed_ = pp.trajectories();
        executedCost_ = objective_.value(executed_, freeFlow_);
        seed.cost = executedCost_;
        bestIsSeedPlan_ = true;

        // Its composite path enters the tree as the first goal path: the search prunes against it
        // and rewires around it.
        TimedPlanPath path = timedPlanPath(*roadmap_, roadmaps_, executed_);
        if (path.vertices.empty())
            return finish("conversion: " + path.failure);
        std::size_t at = 0;
        for (std::size_t k = 1; k < path.vertices.size(); ++k)
        {
            const CompositeVertex &v = path.vertices[k];
            const double cost = cost_[at] + roadmap_->stepCost(node(at), v.data(), motions_);
            at = addNode(v.data(), static_cast<int>(at), cost);
        }
        goalNode_ = static_cast<int>(at);
        bestCost_ = cost_[at];
        seed.converted = true;
        solution_ = path.vertices; // the fallback should PP's own plan ever be refused
        if (objective_.timed())
            offerCandidate(std::move(path.vertices));
        finish("");
    }

    void DrrtStar::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        for (ob::State *s : dataStates_)
            si_->freeState(s);
        dataStates_.clear();
        for (std::size_t n = 0; n < parent_.size(); ++n)
        {
            ob::State *state = si_->allocState();
            for (std::size_t i = 0; i < robotCount_; ++i)
                setRobotPose(state, i, roadmaps_[i]->vertex(node(n)[i]).pose);
            dataStates_.push_back(state);
        }
        for (std::size_t n = 0; n < parent_.size(); ++n)
        {
            const ob::PlannerDataVertex v(dataStates_[n]);
            if (n == 0)
                data.addStartVertex(v);
            else if (static_cast<int>(n) == goalNode_)
                data.addGoalVertex(v);
            else
                data.addVertex(v);
        }
        for (std::size_t n = 1; n < parent_.size(); ++n)
            data.addEdge(ob::PlannerDataVertex(dataStates_[parent_[n]]), ob::PlannerDataVertex(dataStates_[n]));
    }
} // namespace junction::planners
