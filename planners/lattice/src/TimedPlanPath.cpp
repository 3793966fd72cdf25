#include "junction/planners/lattice/TimedPlanPath.h"

#include <algorithm>

namespace junction::planners
{
    namespace
    {
        bool samePose(const Pose &a, const Pose &b)
        {
            return a.x == b.x && a.y == b.y && a.theta == b.theta;
        }

        /** One edge of a robot's plan: the vertex it drives to, over [start, end] of the plan's time. */
        struct Drive
        {
            std::uint32_t target;
            double start, end;
        };
    } // namespace

    TimedPlanPath timedPlanPath(CompositeRoadmap &roadmap, const Lattices &lattices,
                                const std::vector<RobotTrajectory> &trajectories)
    {
        TimedPlanPath out;
        const std::size_t n = roadmap.robotCount();
        if (lattices.size() != n || trajectories.size() != n)
        {
            out.failure = "one lattice and one trajectory per robot expected";
            return out;
        }
        // Each robot's drives, matched edge by edge from its lattice start (the plan's poses are
        // the lattice's own, so they compare exactly).
        std::vector<std::vector<Drive>> drives(n);
        std::vector<std::uint32_t> at(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto &g = roadmap.graph(i);
            const LatticeRoadmap &lattice = *lattices[i];
            const auto &w = trajectories[i].waypoints;
            std::uint32_t v = g.start;
            at[i] = v;
            if (w.empty() || !samePose(w.front().pose, lattice.vertex(v).pose))
            {
                out.failure = "robot " + trajectories[i].id + " does not start at its lattice start";
                return out;
            }
            for (std::size_t k = 1; k < w.size(); ++k)
            {
                if (samePose(w[k].pose, lattice.vertex(v).pose))
                    continue; // waiting
                std::uint32_t next = v;
                for (std::uint32_t e = g.firstOut[v]; e < g.firstOut[v + 1] && next == v; ++e)
                    if (samePose(w[k].pose, lattice.vertex(g.out[e].target).pose))
                        next = g.out[e].target;
                if (next == v)
                {
                    out.failure = "robot " + trajectories[i].id + " leaves its lattice at t=" + std::to_string(w[k].t);
                    return out;
                }
                drives[i].push_back({next, w[k - 1].t, w[k].t});
                v = next;
            }
            if (v != g.goal)
            {
                out.failure = "robot " + trajectories[i].id + " does not end at its lattice goal";
                return out;
            }
        }

        std::vector<std::size_t> done(n, 0), order;
        std::vector<std::uint32_t> to(n), motions(n);
        // The step being tried from `at`: every robot waits but those driving. Checked through
        // StepPairs, which asks the pairs in (i, j) order up to the first conflict, as stepFree
        // would, but keeps the pairs it found free until one of their robots changes: a step
        // differs from the one tried before it in one robot, and the full broad phase of stepFree
        // was most of the conversion's time. The same pairs are checked, so the same cache entries.
        for (std::size_t i = 0; i < n; ++i)
            motions[i] = roadmap.waitMotion(i, at[i]);
        StepPairs pairs(roadmap.conflicts(), motions.data());
        auto setMotion = [&](std::size_t i, std::uint32_t motion)
        {
            if (motions[i] != motion)
            {
                motions[i] = motion;
                pairs.changed(i);
            }
        };
        // Robot i takes its next drive in the step when the step stays free; else it waits again.
        auto tryDrive = [&](std::size_t i)
        {
            std::uint32_t motion;
            double length;
            if (!roadmap.motionBetween(i, at[i], drives[i][done[i]].target, motion, length))
                return false; // stepCost would refuse the step
            setMotion(i, motion);
            std::size_t a, b;
            if (!pairs.firstConflict(a, b))
                return true;
            setMotion(i, roadmap.waitMotion(i, at[i]));
            return false;
        };
        out.vertices.push_back(at);
        for (;;)
        {
            order.clear();
            for (std::size_t i = 0; i < n; ++i)
                if (done[i] < drives[i].size())
                    order.push_back(i);
            if (order.empty())
                return out;
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b)
                             {
                                 const Drive &x = drives[a][done[a]], &y = drives[b][done[b]];
                                 return x.start < y.start || (x.start == y.start && x.end < y.end);
                             });
            std::size_t lead = n;
            for (std::size_t i : order)
                if (tryDrive(i))
                {
                    lead = i;
                    break;
                }
            if (lead == n)
            {
                out.failure = "no robot's next drive is free at composite step " + std::to_string(out.vertices.size());
                out.vertices.clear();
                return out;
            }
            to = at;
            to[lead] = drives[lead][done[lead]].target;
            const double leadEnd = drives[lead][done[lead]].end;
            for (std::size_t i : order)
            {
                if (i == lead || !(drives[i][done[i]].start < leadEnd))
                    continue;
                if (tryDrive(i))
                    to[i] = drives[i][done[i]].target;
            }
            for (std::size_t i = 0; i < n; ++i)
                if (to[i] != at[i])
                {
                    ++done[i];
                    at[i] = to[i];
                    setMotion(i, roadmap.waitMotion(i, at[i]));
                }
            out.vertices.push_back(at);
        }
    }
} // namespace junction::planners
