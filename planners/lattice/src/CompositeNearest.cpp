#include "junction/planners/lattice/CompositeNearest.h"

#include <cstring>
#include <limits>

namespace junction::planners
{
    CompositeNearest::CompositeNearest(std::size_t robots)
      : robots_(robots)
    {
    }

    void CompositeNearest::clear()
    {
        size_ = 0;
        blocks_.clear();
    }

    void CompositeNearest::add(const Vec2 *positions)
    {
        const std::size_t lane = size_ % lanes, stride = 2 * lanes;
        if (lane == 0)
            blocks_.resize(blocks_.size() + robots_ * stride, std::numeric_limits<double>::infinity());
        double *block = blocks_.data() + (size_ / lanes) * robots_ * stride;
        for (std::size_t i = 0; i < robots_; ++i)
        {
            block[i * stride + lane] = positions[i].x;
            block[i * stride + lanes + lane] = positions[i].y;
        }
        ++size_;
    }

    namespace
    {
        // Eight doubles, one per node of a block: GCC's vector extension, done lane by lane with the
        // scalar operations (the same roundings), as SSE2 pairs on the baseline x86-64.
        using Lanes = double __attribute__((vector_size(8 * sizeof(double))));
        using Mask = long __attribute__((vector_size(8 * sizeof(long))));
    } // namespace

    std::size_t CompositeNearest::nearest(const Vec2 *sample) const
    {
        static_assert(sizeof(Lanes) == lanes * sizeof(double));
        std::size_t best = 0;
        double bestD = std::numeric_limits<double>::infinity();
        const std::size_t stride = 2 * lanes, blockCount = (size_ + lanes - 1) / lanes;
        for (std::size_t b = 0; b < blockCount; ++b)
        {
            const double *block = blocks_.data() + b * robots_ * stride;
            Lanes sum = {};
            bool past = false;
            for (std::size_t i = 0; i < robots_; ++i)
            {
                // Each node's sum in robot order, as the plain scan adds it: the same roundings.
                Lanes dx, dy; // loaded unaligned
                std::memcpy(&dx, block + i * stride, sizeof dx);
                std::memcpy(&dy, block + i * stride + lanes, sizeof dy);
                dx -= sample[i].x;
                dy -= sample[i].y;
                sum += dx * dx + dy * dy;
                // Every fourth robot: a block whose partial sums are all at or past the best cannot
                // hold a better node (terms are not negative, and the sums only grow).
                if (i % 4 == 3)
                {
                    const Mask below = sum < bestD;
                    bool any = false;
                    for (std::size_t l = 0; l < lanes; ++l)
                        any = any || below[l] != 0;
                    if (!any)
                    {
                        past = true;
                        break;
                    }
                }
            }
            if (past)
                continue;
            for (std::size_t l = 0; l < lanes; ++l)
                if (sum[l] < bestD)
                {
                    bestD = sum[l];
                    best = b * lanes + l;
                }
        }
        return best;
    }
} // namespace junction::planners
