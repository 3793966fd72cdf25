#include "junction/framework/Rng.h"

#include <cmath>
#include <numbers>

namespace junction
{
    std::uint64_t Rng::index(std::uint64_t n)
    {
        // Lemire's rejection keeps every value equally likely.
        const std::uint64_t threshold = (0 - n) % n;
        for (;;)
        {
            const std::uint64_t r = engine_();
            if (r >= threshold)
                return r % n;
        }
    }

    double Rng::normal(double mean, double sd)
    {
        for (;;)
        {
            const double u = 2.0 * uniform() - 1.0;
            const double v = 2.0 * uniform() - 1.0;
            const double s = u * u + v * v;
            if (s > 0.0 && s < 1.0)
                return mean + sd * u * std::sqrt(-2.0 * std::log(s) / s);
        }
    }

    double Rng::cauchy(double location, double scale)
    {
        double u = uniform();
        while (u == 0.0 || u == 0.5)
            u = uniform();
        return location + scale * std::tan(std::numbers::pi * (u - 0.5));
    }

    std::uint64_t mixSeed(std::uint64_t z)
    {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    std::uint64_t deriveSeed(std::uint64_t master, std::initializer_list<std::uint64_t> path)
    {
        std::uint64_t seed = mixSeed(master);
        for (std::uint64_t key : path)
            seed = mixSeed(seed ^ mixSeed(key));
        return seed;
    }

    std::uint64_t hashName(std::string_view name)
    {
        std::uint64_t h = 0xcbf29ce484222325ULL;
        for (unsigned char c : name)
        {
            h ^= c;
            h *= 0x100000001b3ULL;
        }
        return h;
    }
} // namespace junction
