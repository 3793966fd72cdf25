#pragma once
// Junction planners with their own random stream, so that a benchmark run is reproducible from its
// seed; OMPL's planners draw from OMPL's process-wide generator instead.

#include <cstdint>

namespace junction::planners
{
    class SeededPlanner
    {
    public:
        virtual ~SeededPlanner() = default;
        virtual void setSeed(std::uint64_t seed) = 0;
    };
} // namespace junction::planners
