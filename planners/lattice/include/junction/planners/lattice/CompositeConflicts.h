#pragma once
// Robot-robot checks of composite steps for dRRT*: pairs of roadmap motions under synchronized
// interpolation, with exact broad phases in front of the conservative test (a uniform grid over the
// robots of a step, then boxes and closest approach per pair), cached.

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
        hold across steps and iterations. Broad phase (exact): boxes of the swept discs apart, or
        else the footprints' discs of their half diagonals, whose centres move linearly in t, apart
        at their closest approach over t in [0, 1]: no conflict and no cache entry. Otherwise
        motionsMayCollide (conservative, FootprintSweep.h) decides. Not thread-safe (the cache). */
    class CompositeConflicts
    {
    public:
        struct Stats
        {
            std::uint64_t queries = 0;      // calls of conflict()
            std::uint64_t pairsSkipped = 0; // left out by candidatePairs (never queried)
            std::uint64_t broadRejects = 0; // queries answered by boxes or discs apart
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

        /** A robot pair i < j, packed as (i << 32) | j so that pairs sort lexicographically. */
        using RobotPair = std::uint64_t;
        static std::size_t first(RobotPair p)
        {
            return static_cast<std::size_t>(p >> 32);
        }
        static std::size_t second(RobotPair p)
        {
            return static_cast<std::size_t>(p & 0xffffffffULL);
        }
        /** The robot pairs of one composite step (robot i doing motions[i]) that may conflict, in
            lexicographic order. Broad phase: a uniform grid over the boxes each robot's disc sweeps
            (cells as large as the largest box, so a box covers at most four); a pair sharing a cell
            is kept unless its boxes are apart. Every pair left out has boxes more than a rounding
            margin apart, so its centres stay apart and conflict() would answer false without a
            narrow check: checking the pairs returned in this order asks the same narrow checks as
            all N(N-1)/2 pairs in order. O(N + cells + pairs log pairs/N). */
        void candidatePairs(const std::uint32_t *motions, std::vector<RobotPair> &pairs);
        const Stats &stats() const
        {
            return stats_;
        }

        /** Axis-aligned box of the disc of radius reach around the centre over a motion. */
        struct SweptBox
        {
            double loX, loY, hiX, hiY;
        };
        const SweptBox &box(std::size_t robot, std::uint32_t motion) const
        {
            return boxes_[robot][motion];
        }
        /** Boxes must be this far apart (metres) to be told apart: far above the rounding of
            closestCentreOffset at map scale, so "apart" here always means centresStayApart too. */
        static constexpr double boxMargin = 1e-6;
        /** Boxes more than the margin apart: the robots' centres stay apart, so no conflict. */
        static bool apart(const SweptBox &a, const SweptBox &b);

    private:
        std::uint64_t key(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b) const;
        /** Open addressing with linear probing; a slot holds key + 1 (0 marks it empty). */
        int lookup(std::uint64_t key) const;
        void store(std::uint64_t key, bool value);

        std::vector<RobotMotionTable> robots_;
        std::vector<std::vector<SweptBox>> boxes_; // by robot, motion
        // The grid of candidatePairs: origin, cell size, cells per row and column, and per call the
        // robots of each cell (CSR) and each robot's pairs before sorting.
        double gridX_ = 0.0, gridY_ = 0.0, cell_ = 1.0;
        std::size_t columns_ = 1, rows_ = 1;
        struct CellRange
        {
            std::size_t loX, loY, hiX, hiY;
        };
        std::vector<CellRange> cellRange_;
        std::vector<std::uint32_t> cellStart_, cellRobots_, robotPairs_;
        double maxStep_;
        int motionBits_ = 0; // width of a motion id in the cache key
        std::vector<std::uint64_t> keys_;
        std::vector<std::uint8_t> values_;
        std::size_t used_ = 0;
        Stats stats_;
    };

    /** The candidate pairs of one composite step while its robots' motions change one robot at a time
        (dRRT*'s conflict resolution): firstConflict() is the first conflicting pair in (i, j) order,
        as a scan over all pairs would find it; changed(r) refreshes robot r's pairs after its motion
        changed. A pair found free stays known free until one of its robots changes (the answer
        depends on the two motions alone), so a rescan only asks the pairs still open. The open pairs
        are a bit matrix (row i, bit j > i) and each robot's current box is kept in one array, so a
        change costs N box tests and no list merge. */
    class StepPairs
    {
    public:
        /** motions: one per robot, kept by pointer; change an entry, then call changed(). */
        StepPairs(CompositeConflicts &conflicts, const std::uint32_t *motions);

        /** The first conflicting pair, or false when the step is free. */
        bool firstConflict(std::size_t &i, std::size_t &j);
        void changed(std::size_t r);

    private:
        void setBox(std::size_t r);

        CompositeConflicts &conflicts_;
        const std::uint32_t *motions_;
        std::size_t words_ = 1;           // 64-bit words of a row
        std::vector<std::uint64_t> open_; // may conflict and not known free
        std::size_t firstOpen_ = 0;       // rows before it have no open pair
        // Each robot's box for its current motion, one array per side.
        std::vector<double> loX_, loY_, hiX_, hiY_;
    };
} // namespace junction::planners
