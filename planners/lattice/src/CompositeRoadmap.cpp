#include "junction/planners/lattice/CompositeRoadmap.h"

#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <limits>

namespace junction::planners
{
    CompositeRoadmap::CompositeRoadmap(const Lattices &lattices, const std::vector<RobotSpec> &robots, double maxStep)
      : maxStep_(maxStep)
    {
        if (robots.size() != lattices.size())
            throw PlanningError("composite roadmap: needs one lattice per robot");
        if (!(maxStep > 0.0))
            throw PlanningError("composite roadmap: max_step must be positive");
        graphs_.assign(lattices.size(), {});
        for (std::size_t i = 0; i < lattices.size(); ++i)
        {
            const LatticeRoadmap &roadmap = *lattices[i];
            const LatticeGraph &g = roadmap.graph();
            RobotGraph &rg = graphs_[i];
            const std::size_t nv = roadmap.numVertices();
            rg.firstOut.assign(nv + 1, 0);
            rg.out.clear();
            rg.out.reserve(roadmap.numEdges());
            rg.position.resize(nv);
            rg.station.resize(nv);
            rg.remainingArc.resize(nv);
            rg.costToGo = roadmap.costToGo();
            rg.lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
            rg.hi = {-rg.lo.x, -rg.lo.y};
            const double length = robots[i].length;
            const double width = robots[i].width;
            RobotMotionTable table;
            table.reach = halfDiagonal(length, width);
            table.motions.resize(roadmap.numEdges() + nv);
            for (std::size_t v = 0; v < nv; ++v)
            {
                const LatticeVertex &lv = g[v];
                rg.position[v] = {lv.pose.x, lv.pose.y};
                rg.station[v] = lv.station;
                rg.remainingArc[v] = roadmap.pathLength() - lv.arc;
                rg.lo = {std::min(rg.lo.x, lv.pose.x), std::min(rg.lo.y, lv.pose.y)};
                rg.hi = {std::max(rg.hi.x, lv.pose.x), std::max(rg.hi.y, lv.pose.y)};
                rg.firstOut[v] = static_cast<std::uint32_t>(rg.out.size());
                for (const auto &e : boost::make_iterator_range(boost::out_edges(v, g)))
                {
                    const auto w = boost::target(e, g);
                    rg.out.push_back({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(g[e].id), g[e].length});
                    table.motions[g[e].id] = {lv.pose, g[w].pose, length, width};
                }
                table.motions[roadmap.numEdges() + v] = {lv.pose, lv.pose, length, width};
            }
            rg.firstOut[nv] = static_cast<std::uint32_t>(rg.out.size());
            rg.firstIn.assign(nv + 1, 0);
            rg.in.clear();
            for (std::size_t v = 0; v < nv; ++v)
            {
                rg.firstIn[v] = static_cast<std::uint32_t>(rg.in.size());
                for (const auto &e : boost::make_iterator_range(boost::in_edges(v, g)))
                    rg.in.push_back(static_cast<std::uint32_t>(boost::source(e, g)));
            }
            rg.firstIn[nv] = static_cast<std::uint32_t>(rg.in.size());
            rg.start = static_cast<std::uint32_t>(roadmap.start());
            rg.goal = static_cast<std::uint32_t>(roadmap.goal());
            rg.waitBase = static_cast<std::uint32_t>(roadmap.numEdges());
            rg.speed = robots[i].maxSpeed;
            tables_.push_back(std::move(table));
        }
    }

    bool CompositeRoadmap::motionBetween(std::size_t i, std::uint32_t u, std::uint32_t v, std::uint32_t &motion,
                                         double &length) const
    {
        const RobotGraph &rg = graphs_[i];
        if (u == v)
        {
            motion = rg.waitBase + u;
            length = 0.0;
            return true;
        }
        for (std::uint32_t k = rg.firstOut[u]; k < rg.firstOut[u + 1]; ++k)
            if (rg.out[k].target == v)
            {
                motion = rg.out[k].motion;
                length = rg.out[k].length;
                return true;
            }
        return false;
    }

    bool CompositeRoadmap::adjacent(const std::uint32_t *from, const std::uint32_t *to) const
    {
        bool moves = false;
        for (std::size_t i = 0; i < graphs_.size(); ++i)
        {
            if (from[i] == to[i])
                continue;
            // Edges raise the station by 1 to 3: a cheap reject before scanning the out-edges.
            const int ds = graphs_[i].station[to[i]] - graphs_[i].station[from[i]];
            if (ds < 1 || ds > 3)
                return false;
            std::uint32_t motion;
            double length;
            if (!motionBetween(i, from[i], to[i], motion, length))
                return false;
            moves = true;
        }
        return moves;
    }

    double CompositeRoadmap::stepCost(const std::uint32_t *from, const std::uint32_t *to,
                                      std::vector<std::uint32_t> &motions) const
    {
        double cost = 0.0, duration = 0.0;
        std::size_t running = 0;
        for (std::size_t i = 0; i < graphs_.size(); ++i)
        {
            double length;
            if (!motionBetween(i, from[i], to[i], motions[i], length))
                return -1.0;
            cost += length;
            duration = std::max(duration, length / graphs_[i].speed);
            running += from[i] != graphs_[i].goal ? 1 : 0;
        }
        switch (objective_.kind)
        {
        case ObjectiveKind::Length:
            return cost;
        case ObjectiveKind::Makespan:
            return duration;
        case ObjectiveKind::Flowtime:
        case ObjectiveKind::Delay:
            return duration * static_cast<double>(running);
        case ObjectiveKind::Weighted:
            return cost + objective_.weight * duration * static_cast<double>(running);
        }
        return cost;
    }

    bool CompositeRoadmap::stepFree(const std::vector<std::uint32_t> &motions)
    {
        CompositeConflicts &c = conflicts();
        c.candidatePairs(motions.data(), pairs_);
        for (const CompositeConflicts::RobotPair p : pairs_)
        {
            const std::size_t i = CompositeConflicts::first(p), j = CompositeConflicts::second(p);
            if (c.conflict(i, motions[i], j, motions[j]))
                return false;
        }
        return true;
    }

    double CompositeRoadmap::costToGo(const std::uint32_t *v) const
    {
        double h = 0.0, time = 0.0, latest = 0.0;
        for (std::size_t i = 0; i < graphs_.size(); ++i)
        {
            const double d = graphs_[i].costToGo[v[i]];
            h += d;
            time += d / graphs_[i].speed;
            latest = std::max(latest, d / graphs_[i].speed);
        }
        if (!(h < LatticeRoadmap::unreachable))
            return h; // not w * inf, which is NaN for w = 0
        switch (objective_.kind)
        {
        case ObjectiveKind::Length:
            return h;
        case ObjectiveKind::Makespan:
            return latest;
        case ObjectiveKind::Flowtime:
        case ObjectiveKind::Delay:
            return time;
        case ObjectiveKind::Weighted:
            return h + objective_.weight * time;
        }
        return h;
    }

    void CompositeRoadmap::setMaxStep(double maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("composite roadmap: max_step must be positive");
        maxStep_ = maxStep;
        conflicts_.reset();
    }

    CompositeConflicts &CompositeRoadmap::conflicts()
    {
        if (!conflicts_)
            conflicts_ = std::make_unique<CompositeConflicts>(tables_, maxStep_);
        return *conflicts_;
    }

    const CompositeConflicts::Stats &CompositeRoadmap::conflictStats() const
    {
        static const CompositeConflicts::Stats none;
        return conflicts_ ? conflicts_->stats() : none;
    }
} // namespace junction::planners
