#include "junction/optimizers/de/DeArchive.h"

#include <stdexcept>

namespace junction::optimizers::de
{
    BoundedArchive::BoundedArchive(std::size_t capacity, ArchiveDeletion deletion)
      : capacity_(capacity)
      , deletion_(deletion)
    {
        if (capacity == 0)
            throw std::invalid_argument("archive: capacity must be at least 1");
    }

    void BoundedArchive::insert(const Point &x, double f, Rng &rng)
    {
        if (members_.size() < capacity_)
        {
            members_.x.push_back(x);
            members_.f.push_back(f);
            return;
        }
        std::size_t slot = next_;
        if (deletion_ == ArchiveDeletion::Fifo)
            next_ = (next_ + 1) % capacity_;
        else
            slot = rng.index(capacity_);
        members_.x[slot] = x;
        members_.f[slot] = f;
    }

    std::vector<std::size_t> BoundedArchive::rankedSlots() const
    {
        return ascendingOrder(members_.f);
    }

    void recordOutcomes(const std::vector<Outcome> &outcomes, const Population &pop, BoundedArchive &archive,
                        std::vector<std::size_t> &failures, Rng &rng)
    {
        for (std::size_t i = 0; i < outcomes.size(); ++i)
        {
            if (outcomes[i] == Outcome::Improved)
            {
                archive.insert(pop.x[i], pop.f[i], rng);
                failures[i] = 0;
            }
            else
                ++failures[i];
        }
    }
} // namespace junction::optimizers::de
