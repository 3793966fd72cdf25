#pragma once

#include "junction/framework/Optimizer.h"
#include "junction/optimizers/de/DeOperators.h"

#include <span>
#include <vector>

namespace junction::optimizers
{
    /** UMS-SHADE, SHADE with an underestimation-based multi-mutation strategy (probable source:
        Zhou and Zhang, "Differential evolution with underestimation-based multimutation
        strategy", IEEE Trans. Cybern., 2019; no copy or code was available).

        SHADE part (Tanabe and Fukunaga, "Success-History Based Parameter Adaptation for
        Differential Evolution", CEC 2013): per target a random slot r of the memories gives
        CR_i ~ N(M_CR[r], 0.1) clipped to [0, 1] and F_i ~ Cauchy(M_F[r], 0.1) (redrawn while <= 0,
        truncated to 1); an improving trial records CR_i, F_i and its improvement, and its defeated
        parent enters an archive of at most NP members (random replacement when full); after the
        generation one memory slot takes the improvement-weighted mean of the successful CR and
        the weighted Lehmer mean of the successful F (ShadeMemory). Memories start at CR = 0.5 and
        F = 0.7 (the RADES paper's comparison settings), H = NP = 10, p = 0.2.

        Reconstructed UMS part: each target builds three trials with the same F_i and CR_i,
        current-to-pbest/1 with the archive (SHADE's own), rand/1 and best/1, and evaluates only
        the one with the lowest Lipschitz underestimate L(u) = max_k f_k - K ||u - x_k|| over the
        population's finite-cost members in box-normalised coordinates, with K the largest slope
        between them (LipschitzUnderestimate). Without such a model (fewer than two distinct
        finite members) it evaluates the current-to-pbest/1 trial. One FE per target, NP >= 4. */
    class UmsShade : public Optimizer
    {
    public:
        static ParamSet parameters();
        explicit UmsShade(const ParamSet &params);

    protected:
        void search(ObservedProblem &problem, Rng &rng) const override;

    private:
        de::Settings settings_;
        std::size_t memorySize_;
        double pbest_;
    };

    /** Weights proportional to the improvements; when some are infinite, equal weights on those
        alone; when all are zero, equal weights. */
    std::vector<double> improvementWeights(std::span<const double> improvements);

    /** sum w v^2 / sum w v. */
    double weightedLehmerMean(std::span<const double> values, std::span<const double> weights);

    /** SHADE's success-history memories of CR and F. */
    class ShadeMemory
    {
    public:
        ShadeMemory(std::size_t size, double cr, double f);

        struct Sample
        {
            double cr;
            double f;
        };
        /** CR and F for one target from a uniformly chosen slot. */
        Sample sample(Rng &rng) const;

        /** Writes the weighted mean of cr and the weighted Lehmer mean of f, weighted by
            improvementWeights(improvements), into the current slot and advances it cyclically.
            With no successes nothing changes. */
        void update(std::span<const double> cr, std::span<const double> f, std::span<const double> improvements);

        const std::vector<double> &cr() const
        {
            return cr_;
        }
        const std::vector<double> &f() const
        {
            return f_;
        }
        std::size_t position() const
        {
            return position_;
        }

    private:
        std::vector<double> cr_;
        std::vector<double> f_;
        std::size_t position_ = 0;
    };

    /** L(u) = max_k f_k - K ||u - x_k|| over the finite-cost members (box-normalised distance),
        K the largest slope |f_a - f_b| / ||x_a - x_b|| among them: a lower bound on f wherever f
        is K-Lipschitz, equal to f_k at x_k. */
    class LipschitzUnderestimate
    {
    public:
        /** Keeps references to pop and bounds, which must outlive it. */
        LipschitzUnderestimate(const de::Population &pop, const Bounds &bounds);

        /** False without two finite members at distinct points, or with an infinite slope. */
        bool usable() const
        {
            return usable_;
        }
        double slope() const
        {
            return slope_;
        }
        double operator()(std::span<const double> u) const;

        /** Index of the candidate with the lowest underestimate (the first on ties); 0 if unusable. */
        std::size_t mostPromising(const std::vector<de::Point> &candidates) const;

    private:
        const Bounds &bounds_;
        std::vector<const de::Point *> x_;
        std::vector<double> f_;
        double slope_ = 0.0;
        bool usable_ = false;
    };
} // namespace junction::optimizers
