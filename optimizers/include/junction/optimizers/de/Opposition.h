#pragma once
// Opposition-based learning for the DE family: the opposite points of OBDE (Rahnamayan et al.
// 2008) and the beta-distributed stochastic opposites of BetaCODE (Park and Lee 2016).

#include "junction/framework/Problem.h"
#include "junction/framework/Rng.h"
#include "junction/optimizers/de/DeOperators.h"

#include <span>
#include <vector>

namespace junction::optimizers::de
{
    /** Per-dimension interval [lower, upper] (the box, or the population's extent). */
    using Interval = Bounds;

    /** The smallest box holding every point (ODE's dynamic interval [MIN_j, MAX_j]). */
    Interval extent(const std::vector<Point> &points);

    /** a_j + b_j - x_j, kept inside [a_j, b_j] against rounding. With the box this is ODE's
        static opposite; with extent(population) it is the dynamic opposite of generation jumping. */
    Point opposite(std::span<const double> x, const Interval &interval);

    /** Beta(a, b) for shapes a, b >= 1, as G_a / (G_a + G_b) with Marsaglia-Tsang gamma draws
        built on Rng's own normal and uniform, so sequences are identical across standard libraries. */
    double sampleBeta(Rng &rng, double a, double b);

    /** Power mean (exponent 1/2) of the pairwise RMS distances in box-normalised coordinates:
        0 for a collapsed population, about 0.4 for a uniform one. O(NP^2 D). */
    double populationDiversity(const std::vector<Point> &points, const Bounds &bounds);

    /** How a beta opposite is placed, per normalised coordinate y in the interval. */
    enum class OppositionMode
    {
        Far, ///< beta mode at 1 - y: the classical opposite side (exploration)
        Near ///< beta mode at (y + 1/2) / 2: between y and the interval's centre (exploitation)
    };

    /** A stochastic opposite of x inside the interval. Each coordinate is changed with
        probability dimensionRate (at least one, jrand-style; zero-width dimensions never change):
        y ~ Beta(1 + m (kappa - 2), 1 + (1 - m)(kappa - 2)) around the mode m of `mode`, so
        kappa = 2 is uniform and larger kappa concentrates on the mode. */
    Point betaOpposite(std::span<const double> x, const Interval &interval, OppositionMode mode, double kappa,
                       double dimensionRate, Rng &rng);
} // namespace junction::optimizers::de
