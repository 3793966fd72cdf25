#include "junction/planners/lattice/CompositeConflicts.h"

#include "junction/planners/scenario/PlanningError.h"

#include <algorithm>
#include <bit>
#include <limits>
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
        boxes_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double r = robots_[i].reach;
            boxes_[i].reserve(robots_[i].motions.size());
            for (const FootprintMotion &m : robots_[i].motions)
                boxes_[i].push_back({std::min(m.from.x, m.to.x) - r, std::min(m.from.y, m.to.y) - r,
                                     std::max(m.from.x, m.to.x) + r, std::max(m.from.y, m.to.y) + r});
        }
        // The grid covers every box; a cell is as large as the largest box.
        double loX = std::numeric_limits<double>::infinity(), loY = loX, hiX = -loX, hiY = -loX, size = 0.0;
        for (const auto &robot : boxes_)
            for (const SweptBox &box : robot)
            {
                loX = std::min(loX, box.loX);
                loY = std::min(loY, box.loY);
                hiX = std::max(hiX, box.hiX);
                hiY = std::max(hiY, box.hiY);
                size = std::max({size, box.hiX - box.loX, box.hiY - box.loY});
            }
        if (size > 0.0)
        {
            gridX_ = loX;
            gridY_ = loY;
            cell_ = size;
            // At most 2^20 cells: a map far larger than its robots' boxes gets coarser cells.
            while ((hiX - loX) / cell_ * (hiY - loY) / cell_ > double(1 << 20))
                cell_ *= 2.0;
            columns_ = static_cast<std::size_t>((hiX - loX) / cell_) + 1;
            rows_ = static_cast<std::size_t>((hiY - loY) / cell_) + 1;
        }
    }

    bool CompositeConflicts::apart(const SweptBox &a, const SweptBox &b)
    {
        // Centre i stays in [lo + r_i, hi - r_i] on each axis over its motion (linear in t), so
        // boxes apart by more than the margin keep the centres more than r_i + r_j apart.
        return b.loX - a.hiX > boxMargin || a.loX - b.hiX > boxMargin || b.loY - a.hiY > boxMargin ||
               a.loY - b.hiY > boxMargin;
    }

    void CompositeConflicts::candidatePairs(const std::uint32_t *motions, std::vector<RobotPair> &pairs)
    {
        pairs.clear();
        const std::size_t n = robots_.size();
        auto box = [&](std::size_t r) -> const SweptBox & { return boxes_[r][motions[r]]; };
        auto column = [&](double x)
        { return std::min(columns_ - 1, static_cast<std::size_t>(std::max(0.0, x - gridX_) / cell_)); };
        auto row = [&](double y)
        { return std::min(rows_ - 1, static_cast<std::size_t>(std::max(0.0, y - gridY_) / cell_)); };
        // Cell ranges of the boxes grown by the margin: boxes that apart() does not tell apart then
        // share a cell, the one at the larger of their low columns and rows among them.
        cellRange_.resize(n);
        for (std::size_t r = 0; r < n; ++r)
        {
            const SweptBox &b = box(r);
            cellRange_[r] = {column(b.loX - boxMargin), row(b.loY - boxMargin), column(b.hiX + boxMargin),
                             row(b.hiY + boxMargin)};
        }
        auto forCells = [&](std::size_t r, auto visit)
        {
            const CellRange &c = cellRange_[r];
            for (std::size_t cy = c.loY; cy <= c.hiY; ++cy)
                for (std::size_t cx = c.loX; cx <= c.hiX; ++cx)
                    visit(cy * columns_ + cx);
        };
        // Robots of each cell, as CSR (counted, then filled).
        cellStart_.assign(columns_ * rows_ + 1, 0);
        for (std::size_t r = 0; r < n; ++r)
            forCells(r, [&](std::size_t c) { ++cellStart_[c + 1]; });
        for (std::size_t c = 1; c < cellStart_.size(); ++c)
            cellStart_[c] += cellStart_[c - 1];
        cellRobots_.resize(cellStart_.back());
        robotPairs_.assign(cellStart_.begin(), cellStart_.end() - 1); // fill positions
        for (std::size_t r = 0; r < n; ++r)
            forCells(r, [&](std::size_t c) { cellRobots_[robotPairs_[c]++] = static_cast<std::uint32_t>(r); });
        // Each robot's partners j > i; a pair that shares several cells counts in the one holding the
        // low corner of the boxes' intersection.
        for (std::size_t i = 0; i < n; ++i)
        {
            const SweptBox &bi = box(i);
            robotPairs_.clear();
            const CellRange &ci = cellRange_[i];
            forCells(i,
                     [&](std::size_t c)
                     {
                         for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
                         {
                             const std::uint32_t j = cellRobots_[k];
                             if (j <= i || apart(bi, box(j)))
                                 continue;
                             const CellRange &cj = cellRange_[j];
                             if (std::max(ci.loY, cj.loY) * columns_ + std::max(ci.loX, cj.loX) == c)
                                 robotPairs_.push_back(j);
                         }
                     });
            std::sort(robotPairs_.begin(), robotPairs_.end());
            for (const std::uint32_t j : robotPairs_)
                pairs.push_back((RobotPair(i) << 32) | j);
        }
        stats_.pairsSkipped += n * (n - 1) / 2 - pairs.size();
    }

    StepPairs::StepPairs(CompositeConflicts &conflicts, const std::uint32_t *motions)
      : conflicts_(conflicts)
      , motions_(motions)
    {
        const std::size_t n = conflicts_.robotCount();
        words_ = (n + 63) / 64;
        open_.assign(n * words_, 0);
        loX_.resize(n);
        loY_.resize(n);
        hiX_.resize(n);
        hiY_.resize(n);
        for (std::size_t r = 0; r < n; ++r)
            setBox(r);
        std::vector<CompositeConflicts::RobotPair> pairs;
        conflicts_.candidatePairs(motions_, pairs);
        for (const CompositeConflicts::RobotPair p : pairs)
        {
            const std::size_t j = CompositeConflicts::second(p);
            open_[CompositeConflicts::first(p) * words_ + j / 64] |= std::uint64_t(1) << (j % 64);
        }
    }

    void StepPairs::setBox(std::size_t r)
    {
        const CompositeConflicts::SweptBox &b = conflicts_.box(r, motions_[r]);
        loX_[r] = b.loX;
        loY_[r] = b.loY;
        hiX_[r] = b.hiX;
        hiY_[r] = b.hiY;
    }

    bool StepPairs::firstConflict(std::size_t &i, std::size_t &j)
    {
        // The rows before firstOpen_ hold no open pair: the scan starts there, in the same order.
        const std::size_t n = loX_.size();
        for (std::size_t a = firstOpen_; a < n; ++a)
        {
            for (std::size_t w = 0; w < words_; ++w)
            {
                std::uint64_t &word = open_[a * words_ + w];
                while (word != 0)
                {
                    const std::size_t b = 64 * w + static_cast<std::size_t>(std::countr_zero(word));
                    if (conflicts_.conflict(a, motions_[a], b, motions_[b]))
                    {
                        i = a;
                        j = b;
                        firstOpen_ = a;
                        return true;
                    }
                    word &= word - 1; // found free: closed until a or b changes
                }
            }
            firstOpen_ = a + 1; // every pair of row a found free
        }
        return false;
    }

    void StepPairs::changed(std::size_t r)
    {
        // Every pair of r is open again unless the boxes are apart (CompositeConflicts::apart with
        // r's box first, term for term, so the answers are the same); each answer goes straight
        // into its bit.
        setBox(r);
        const std::size_t n = loX_.size();
        const double loX = loX_[r], loY = loY_[r], hiX = hiX_[r], hiY = hiY_[r];
        constexpr double m = CompositeConflicts::boxMargin;
        auto near = [&](std::size_t s)
        { return !(loX_[s] - hiX > m || loX - hiX_[s] > m || loY_[s] - hiY > m || loY - hiY_[s] > m); };
        const std::uint64_t bit = std::uint64_t(1) << (r % 64);
        std::size_t opened = n;             // the first row given an open pair
        for (std::size_t s = 0; s < r; ++s) // column r of the rows above
        {
            std::uint64_t &word = open_[s * words_ + r / 64];
            if (near(s))
            {
                word |= bit;
                opened = std::min(opened, s);
            }
            else
                word &= ~bit;
        }
        std::uint64_t *row = &open_[r * words_];
        std::fill(row, row + words_, 0);
        std::uint64_t any = 0;
        for (std::size_t s = r + 1; s < n; ++s)
        {
            const std::uint64_t b = std::uint64_t(near(s)) << (s % 64);
            row[s / 64] |= b;
            any |= b;
        }
        if (any != 0)
            opened = std::min(opened, r);
        firstOpen_ = std::min(firstOpen_, opened);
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
        if (apart(boxes_[i][a], boxes_[j][b]) || centresStayApart(ma, mb, ri.reach + rj.reach))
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
