#pragma once
// Robot-robot checks of composite steps for dRRT*: pairs of roadmap motions under synchronized
// interpolation, with an exact broad phase in front of the conservative test, cached.

#include "junction/planners/scenario/FootprintSweep.h"

#include <cstdint>
#include <vector>

namespace junction::planners
{
    /** A robot's motions (roadmap edges, and waits with from == to), indexed by motion id. */
    struct RobotMotionTable
    {
        double reach = 0.0; // half diagonal of the footprint
        std::vector<FootprintMotion> motions;
    };

    /** Pairwise conflicts of robot motions for one set of roadmaps. Both robots of a pair are at the
        same fraction t of their motions at every instant, so whether two motions conflict depends
        on the two motions alone: answers are cached by (robot i, motion a, robot j, motion b) and
        hold across steps and iterations. Broad phase (exact): the footprints lie in discs of their
        half diagonals whose centres move linearly in t; when the closest approach of the two discs
        over t in [0, 1] leaves them apart, there is no conflict and no cache entry. Otherwise
        motionsMayCollide (conservative, FootprintSweep.h) decides. Not thread-safe (the cache). */
    class CompositeConflicts
    {
    public:
        struct Stats
        {
            std::uint64_t queries = 0;
            std::uint64_t broadRejects = 0;
            std::uint64_t cacheHits = 0;
            std::uint64_t narrowChecks = 0;
        };

        /** maxStep: no footprint point moves more than this between two samples of the narrow phase. */
        CompositeConflicts(std::vector<RobotMotionTable> robots, double maxStep);

        std::size_t robotCount() const
        {
            return robots_.size();
        }
        const RobotMotionTable &robot(std::size_t i) const
        {
            return robots_[i];
        }

        /** True when robot i doing motion a and robot j doing motion b may collide (i != j). */
        bool conflict(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b);

        const Stats &stats() const
        {
            return stats_;
        }

    private:
        std::uint64_t key(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b) const;
        /** Open addressing with linear probing; a slot holds key + 1 (0 marks it empty). */
        int lookup(std::uint64_t key) const;
        void store(std::uint64_t key, bool value);

        std::vector<RobotMotionTable> robots_;
        double maxStep_;
        int motionBits_ = 0; // width of a motion id in the cache key
        std::vector<std::uint64_t> keys_;
        std::vector<std::uint8_t> values_;
        std::size_t used_ = 0;
        Stats stats_;
    };

} // namespace junction::planners
