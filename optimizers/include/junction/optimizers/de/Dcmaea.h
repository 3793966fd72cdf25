#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

namespace junction::optimizers
{
    /** DCMAEA, differential covariance matrix adaptation evolutionary algorithm (Ghosh, Das,
        Roy, Islam and Suganthan, "A Differential Covariance Matrix Adaptation Evolutionary
        Algorithm for real parameter optimization", Information Sciences 182, 2012), following
        RobustOptimizer's dcmaeabin.m.

        Every generation first updates a CMA-ES model (mean m, step size sigma, covariance
        C = B D^2 B^T, paths p_s and p_c, Hansen's default constants, no h_sigma stall) from the
        best floor(NP/2) members of the sorted population, then builds per target
            v_i = (1 - P) m + P x_i + P F_i (x_r1 - x_r2) + (1 - P) sigma B D z_i,
        with the mixing weight P = 0.5 (1 + FEs / MaxFEs) growing from 0.5 to 1, F_i ~ U[0.5, 1),
        CR_i ~ N(CR, 0.1) clipped to [0, 1], z_i ~ N(0, I), then binomial crossover with x_i,
        bound repair and greedy selection. As in the reference code the z of each target's latest
        trial is kept (winning or not) and sorted along with the population, and p_s is driven by
        the weighted mean of those z. Deviations: r2 also differs from i (the reference code
        forgets this), so NP >= 3; sigma is kept within [1e-12, 1e12] times the widest box side so
        that (m - m_old) / sigma stays finite on long runs. F is drawn, so the paper's F = 0.7 does
        not apply; CR = 0.5 is the mean of CR_i. */
    class Dcmaea : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit Dcmaea(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
    };

    /** The mixing weight P = 0.5 (1 + evaluations / budget). */
    double dcmaeaMixingWeight(std::size_t evaluations, std::size_t budget);

    /** (1 - P) mean + P x + P F (a - b) + (1 - P) step, where step = sigma B D z. */
    de::Point dcmaeaMutant(double P, std::span<const double> mean, std::span<const double> x, std::span<const double> a,
                           std::span<const double> b, double F, std::span<const double> step);
} // namespace junction::optimizers
