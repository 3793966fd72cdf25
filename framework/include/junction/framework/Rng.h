#pragma once
// One seeded engine type used by every stochastic component, and the rule that derives
// independent per-run seeds from a master seed.

#include <cstdint>
#include <initializer_list>
#include <random>
#include <string_view>

namespace junction
{
    /** Mersenne-Twister 64 with the draws Junction needs. Draw helpers are implemented on the raw
        engine output (not std:: distributions) where that keeps sequences identical across
        standard libraries. */
    class Rng
    {
    public:
        using Engine = std::mt19937_64;

        explicit Rng(std::uint64_t seed)
          : seed_(seed)
          , engine_(seed)
        {
        }

        std::uint64_t seed() const
        {
            return seed_;
        }

        /** Uniform in [0, 1) with 53 random bits. */
        double uniform()
        {
            return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
        }

        /** Uniform in [lo, hi). */
        double uniform(double lo, double hi)
        {
            return lo + (hi - lo) * uniform();
        }

        /** Uniform integer in [0, n), n > 0, without modulo bias. */
        std::uint64_t index(std::uint64_t n);

        /** Gaussian by the polar Box-Muller method (no cached second value, so no hidden state). */
        double normal(double mean = 0.0, double sd = 1.0);

        double cauchy(double location, double scale);

        /** A fresh 64-bit seed for a child component (an OMPL planner, NLopt, ...). */
        std::uint64_t nextSeed()
        {
            return engine_();
        }

        Engine &engine()
        {
            return engine_;
        }

    private:
        std::uint64_t seed_;
        Engine engine_;
    };

    /** SplitMix64 finaliser: a bijective mix of 64 bits. */
    std::uint64_t mixSeed(std::uint64_t value);

    /** Seed of a sub-stream, e.g. deriveSeed(master, {cellHash, run}); independent of evaluation order. */
    std::uint64_t deriveSeed(std::uint64_t master, std::initializer_list<std::uint64_t> path);

    /** Stable 64-bit hash of a name (FNV-1a), for deriving seeds from scenario or optimizer names. */
    std::uint64_t hashName(std::string_view name);
} // namespace junction
