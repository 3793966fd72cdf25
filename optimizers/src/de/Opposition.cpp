#include "junction/optimizers/de/Opposition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace junction::optimizers::de
{
    namespace
    {
        /** Marsaglia and Tsang (2000), "A Simple Method for Generating Gamma Variables", shape >= 1. */
        double sampleGamma(Rng &rng, double shape)
        {
            const double d = shape - 1.0 / 3.0;
            const double c = 1.0 / std::sqrt(9.0 * d);
            for (;;)
            {
                const double z = rng.normal();
                double v = 1.0 + c * z;
                if (v <= 0.0)
                    continue;
                v = v * v * v;
                const double u = rng.uniform();
                if (u < 1.0 - 0.0331 * z * z * z * z || std::log(u) < 0.5 * z * z + d * (1.0 - v + std::log(v)))
                    return d * v;
            }
        }
    } // namespace

    Interval extent(const std::vector<Point> &points)
    {
        Interval out{points.front(), points.front()};
        for (const Point &x : points)
            for (std::size_t j = 0; j < x.size(); ++j)
            {
                out.lower[j] = std::min(out.lower[j], x[j]);
                out.upper[j] = std::max(out.upper[j], x[j]);
            }
        return out;
    }

    Point opposite(std::span<const double> x, const Interval &interval)
    {
        Point o(x.size());
        for (std::size_t j = 0; j < o.size(); ++j)
            o[j] = std::clamp(interval.lower[j] + interval.upper[j] - x[j], interval.lower[j], interval.upper[j]);
        return o;
    }

    double sampleBeta(Rng &rng, double a, double b)
    {
        if (!(a >= 1.0 && b >= 1.0))
            throw std::invalid_argument("sampleBeta: shapes must be >= 1");
        const double ga = sampleGamma(rng, a);
        const double gb = sampleGamma(rng, b);
        return ga / (ga + gb);
    }

    double populationDiversity(const std::vector<Point> &points, const Bounds &bounds)
    {
        if (points.size() < 2)
            return 0.0;
        const double rootDimension = std::sqrt(static_cast<double>(bounds.dimension()));
        double sum = 0.0;
        std::size_t pairs = 0;
        for (std::size_t a = 0; a < points.size(); ++a)
            for (std::size_t b = a + 1; b < points.size(); ++b)
            {
                sum += std::sqrt(normalisedDistance(points[a], points[b], bounds) / rootDimension);
                ++pairs;
            }
        const double mean = sum / static_cast<double>(pairs);
        return mean * mean;
    }

    Point betaOpposite(std::span<const double> x, const Interval &interval, OppositionMode mode, double kappa,
                       double dimensionRate, Rng &rng)
    {
        Point o(x.begin(), x.end());
        const std::size_t jrand = rng.index(o.size());
        for (std::size_t j = 0; j < o.size(); ++j)
        {
            const bool change = rng.uniform() < dimensionRate || j == jrand;
            const double lo = interval.lower[j];
            const double width = interval.upper[j] - lo;
            if (!change || !(width > 0.0))
                continue;
            const double y = std::clamp((x[j] - lo) / width, 0.0, 1.0);
            const double m = mode == OppositionMode::Far ? 1.0 - y : 0.5 * (y + 0.5);
            const double sample = sampleBeta(rng, 1.0 + m * (kappa - 2.0), 1.0 + (1.0 - m) * (kappa - 2.0));
            o[j] = std::clamp(lo + sample * width, lo, interval.upper[j]);
        }
        return o;
    }
} // namespace junction::optimizers::de
