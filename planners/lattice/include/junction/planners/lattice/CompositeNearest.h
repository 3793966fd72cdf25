#pragma once
// The positions of dRRT*'s tree nodes (one point per robot) and the scan for the node nearest to a
// composite sample: the smallest sum over robots, in robot order, of dx^2 + dy^2, the first node
// of that sum on ties. Stored by blocks of eight nodes, robot by robot, so that the scan sums eight
// nodes at once (the compiler vectorizes it) and drops a block once all its partial sums are past
// the best. The early exit per node of a plain scan saved little: on cross-24 a node took 21 of its
// 24 terms, and the scan was a fifth of a makespan evaluation (docs/performance.md).

#include "junction/planners/scenario/Geometry.h"

#include <cstddef>
#include <vector>

namespace junction::planners
{
    class CompositeNearest
    {
    public:
        explicit CompositeNearest(std::size_t robots = 0);

        /** Forgets every node; keeps the robot count and the memory. */
        void clear();
        /** Appends a node: positions[i] is robot i's point (robots() of them). */
        void add(const Vec2 *positions);
        /** The first node of the smallest squared composite distance to the sample (robots() points),
            the same sums and the same node as the plain scan; 0 when there is none. */
        std::size_t nearest(const Vec2 *sample) const;

        std::size_t robots() const
        {
            return robots_;
        }
        std::size_t size() const
        {
            return size_;
        }

    private:
        static constexpr std::size_t lanes = 8;
        std::size_t robots_;
        std::size_t size_ = 0;
        // Block b, robot i: x of its eight nodes at [(b robots + i) 2 lanes], then their y. Lanes past
        // size_ hold infinity: their sums are infinite, never below a best.
        std::vector<double> blocks_;
    };
} // namespace junction::planners
