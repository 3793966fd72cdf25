#pragma once
// A bounded archive of points with their costs, shared by the DE variants that keep one: RADES and
// DESPS (recent successful trials) and SHADE (defeated parents).

#include "junction/framework/Rng.h"
#include "junction/optimizers/de/DeOperators.h"

#include <cstddef>
#include <vector>

namespace junction::optimizers::de
{
    /** Which member a full archive gives up for a new one. */
    enum class ArchiveDeletion
    {
        Fifo,  ///< the oldest (a circular write pointer, as RobustOptimizer's SPS archive)
        Random ///< a uniformly random existing member (JADE/SHADE); the newcomer always stays
    };

    /** Holds at most `capacity` members in slots 0..size()-1. Slots keep their position: an
        overwrite replaces a member in place, so "slot i" is a stable address. */
    class BoundedArchive
    {
    public:
        BoundedArchive(std::size_t capacity, ArchiveDeletion deletion);

        /** Appends while there is room, then overwrites per the deletion policy. */
        void insert(const Point &x, double f, Rng &rng);

        std::size_t size() const
        {
            return members_.size();
        }
        std::size_t capacity() const
        {
            return capacity_;
        }
        const Point &operator[](std::size_t slot) const
        {
            return members_.x[slot];
        }
        double cost(std::size_t slot) const
        {
            return members_.f[slot];
        }
        /** Slots sorted by cost, best first (stable). */
        std::vector<std::size_t> rankedSlots() const;
        const Population &members() const
        {
            return members_;
        }

    private:
        std::size_t capacity_;
        ArchiveDeletion deletion_;
        Population members_;
        std::size_t next_ = 0; // FIFO: the oldest slot once full
    };

    /** The successful-archive bookkeeping of RADES and DESPS after a generation: an improved
        target's new point enters the archive (in index order) and resets its failure counter;
        a tie or a rejection increments it. */
    void recordOutcomes(const std::vector<Outcome> &outcomes, const Population &pop, BoundedArchive &archive,
                        std::vector<std::size_t> &failures, Rng &rng);
} // namespace junction::optimizers::de
