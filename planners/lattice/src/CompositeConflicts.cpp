#include "junction/planners/lattice/CompositeConflicts.h"

#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>
#include <utility>

namespace junction::planners
{
    CompositeConflicts::CompositeConflicts(std::vector<RobotMotionTable> robots, double maxStep)
      : robots_(std::move(robots))
      , maxStep_(maxStep)
    {
        if (!(maxStep > 0.0))
            throw PlanningError("composite conflicts: maxStep must be positive");
        // The cache key packs the ordered robot pair (i n + j) and both motion ids; the widths follow
        // the problem, so that 100 robots fit as well as 2 (63 bits: key + 1 must not wrap).
        const std::size_t n = robots_.size();
        std::size_t motions = 1;
        for (const auto &r : robots_)
            motions = std::max(motions, r.motions.size());
        motionBits_ = std::bit_width(motions);
        const int pairBits = std::bit_width(std::max<std::size_t>(1, n * n));
        if (pairBits + 2 * motionBits_ > 63)
            throw PlanningError("composite conflicts: " + std::to_string(n) + " robots with up to " +
                                std::to_string(motions) + " roadmap motions each do not fit the 63-bit cache key");
        keys_.assign(1024, 0);
        values_.assign(1024, 0);
    }

    std::uint64_t CompositeConflicts::key(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b) const
    {
        return (std::uint64_t(i * robots_.size() + j) << (2 * motionBits_)) | (std::uint64_t(a) << motionBits_) | b;
    }

    int CompositeConflicts::lookup(std::uint64_t k) const
    {
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t s = (k * 0x9E3779B97F4A7C15ULL) >> (64 - std::countr_zero(keys_.size()));; s = (s + 1) & mask)
        {
            if (keys_[s] == 0)
                return -1;
            if (keys_[s] == k + 1)
                return values_[s];
        }
    }

    void CompositeConflicts::store(std::uint64_t k, bool value)
    {
        if (2 * (used_ + 1) > keys_.size())
        {
            std::vector<std::uint64_t> oldKeys(2 * keys_.size(), 0);
            std::vector<std::uint8_t> oldValues(2 * keys_.size(), 0);
            oldKeys.swap(keys_);
            oldValues.swap(values_);
            used_ = 0;
            for (std::size_t s = 0; s < oldKeys.size(); ++s)
                if (oldKeys[s] != 0)
                    store(oldKeys[s] - 1, oldValues[s] != 0);
        }
        const std::size_t mask = keys_.size() - 1;
        std::size_t s = (k * 0x9E3779B97F4A7C15ULL) >> (64 - std::countr_zero(keys_.size()));
        while (keys_[s] != 0)
            s = (s + 1) & mask;
        keys_[s] = k + 1;
        values_[s] = value ? 1 : 0;
        ++used_;
    }

    bool CompositeConflicts::conflict(std::size_t i, std::uint32_t a, std::size_t j, std::uint32_t b)
    {
        if (i > j)
        {
            std::swap(i, j);
            std::swap(a, b);
        }
        ++stats_.queries;
        const RobotMotionTable &ri = robots_[i];
        const RobotMotionTable &rj = robots_[j];
        const FootprintMotion &ma = ri.motions[a];
        const FootprintMotion &mb = rj.motions[b];
        if (centresStayApart(ma, mb, ri.reach + rj.reach))
        {
            ++stats_.broadRejects;
            return false;
        }
        const std::uint64_t k = key(i, a, j, b);
        if (const int cached = lookup(k); cached >= 0)
        {
            ++stats_.cacheHits;
            return cached != 0;
        }
        ++stats_.narrowChecks;
        const bool result = motionsMayCollide(ma, mb, maxStep_);
        store(k, result);
        return result;
    }
} // namespace junction::planners
