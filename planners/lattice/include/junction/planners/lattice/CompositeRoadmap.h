#pragma once
// The composite (tensor-product) roadmap of all robots that dRRT* searches, never built: a composite
// vertex is one lattice vertex per robot, a composite step moves each robot along an out-edge of
// its lattice or keeps it waiting (docs/planning.md, "Composite steps, time and collisions"). Holds
// a flat copy of each robot's lattice for the inner loops, the robots' motion tables and their
// cached conflicts.

#include "junction/planners/lattice/CompositeConflicts.h"
#include "junction/planners/lattice/LatticeRoadmap.h"
#include "junction/planners/scenario/Objective.h"
#include "junction/planners/scenario/Scenario.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace junction::planners
{
    class CompositeRoadmap
    {
    public:
        /** An out-edge of a robot's lattice: its target vertex, motion id and length. */
        struct OutMotion
        {
            std::uint32_t target;
            std::uint32_t motion;
            double length;
        };

        /** Flat copy of one robot's lattice (CSR adjacency both ways) with what the search reads per vertex. */
        struct RobotGraph
        {
            std::vector<std::uint32_t> firstOut; // CSR offsets, size V + 1
            std::vector<OutMotion> out;
            std::vector<std::uint32_t> firstIn;
            std::vector<std::uint32_t> in; // sources of the in-edges
            std::vector<Vec2> position;
            std::vector<double> costToGo;
            std::vector<double> remainingArc;
            std::vector<int> station;
            std::uint32_t start = 0;
            std::uint32_t goal = 0;
            std::uint32_t waitBase = 0; // motion id of waiting at v is waitBase + v
            double speed = 1.0;         // the robot's maximum speed v_i
            Vec2 lo, hi;                // bounding box of the vertices, for sampling
        };

        /** One lattice per robot, in the same order; maxStep: resolution of the robot-robot tests. */
        CompositeRoadmap(const Lattices &lattices, const std::vector<RobotSpec> &robots, double maxStep);

        std::size_t robotCount() const
        {
            return graphs_.size();
        }
        const RobotGraph &graph(std::size_t i) const
        {
            return graphs_[i];
        }
        /** Motion id of robot i waiting at vertex v. */
        std::uint32_t waitMotion(std::size_t i, std::uint32_t v) const
        {
            return graphs_[i].waitBase + v;
        }

        /** Motion of robot i from u to v (v == u: wait) and its length; false when no such edge. */
        bool motionBetween(std::size_t i, std::uint32_t u, std::uint32_t v, std::uint32_t &motion,
                           double &length) const;
        /** True when every robot can go from `from` to `to` in one composite step. */
        bool adjacent(const std::uint32_t *from, const std::uint32_t *to) const;
        /** The objective steps are costed by (default `length`). */
        void setObjective(const Objective &objective)
        {
            objective_ = objective;
        }
        const Objective &objective() const
        {
            return objective_;
        }
        /** Cost of the step under the objective, with each robot's motion, or -1 when some robot has
            no such edge. The step lasts T = max_i len_i / v_i. length: sum of the edge lengths
            (waiting is free); makespan: T; flowtime and delay: T times the robots not yet at their
            goal (a robot at its goal has arrived: it has no out-edge); weighted: length + w * that. */
        double stepCost(const std::uint32_t *from, const std::uint32_t *to, std::vector<std::uint32_t> &motions) const;
        /** H, admissible for the objective. With d_i the lattice cost-to-go of robot i and t_i = d_i / v_i
            its free-flow time to go: length sum d_i; makespan max t_i; flowtime and delay sum t_i;
            weighted sum d_i + w sum t_i. */
        double costToGo(const std::uint32_t *v) const;

        /** True when robot i doing motion a and robot j doing motion b may collide (cached). */
        bool conflict(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b)
        {
            return conflicts().conflict(i, a, j, b);
        }
        /** True when no two robots' motions of a step conflict (the candidate pairs only, in order). */
        bool stepFree(const std::vector<std::uint32_t> &motions);

        double maxStep() const
        {
            return maxStep_;
        }
        /** Sets the resolution and drops the conflict cache (set it again to start cold). */
        void setMaxStep(double maxStep);
        /** The cached conflicts, made on first use at the current resolution and kept until it is set
            again: the answers depend on the two motions alone. */
        CompositeConflicts &conflicts();
        /** The cache's counters; zeros before the first conflict test. */
        const CompositeConflicts::Stats &conflictStats() const;

    private:
        std::vector<RobotGraph> graphs_;
        std::vector<RobotMotionTable> tables_;
        double maxStep_;
        Objective objective_;
        std::unique_ptr<CompositeConflicts> conflicts_;
        std::vector<CompositeConflicts::RobotPair> pairs_; // stepFree's buffer
    };
} // namespace junction::planners
