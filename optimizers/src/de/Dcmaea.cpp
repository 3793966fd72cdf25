#include "junction/optimizers/de/Dcmaea.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace junction::optimizers
{
    namespace
    {
        Eigen::Map<const Eigen::VectorXd> asVector(const de::Point &x)
        {
            return {x.data(), static_cast<Eigen::Index>(x.size())};
        }

        /** The CMA-ES half of DCMAEA: Hansen's constants and the update from the sorted population. */
        class CmaModel
        {
        public:
            CmaModel(const Bounds &bounds, std::size_t np)
            {
                const auto n = static_cast<Eigen::Index>(bounds.dimension());
                const double d = static_cast<double>(n);
                mu_ = std::max<std::size_t>(1, np / 2);
                weights_.resize(static_cast<Eigen::Index>(mu_));
                for (std::size_t k = 0; k < mu_; ++k)
                    weights_[static_cast<Eigen::Index>(k)] = std::log(double(mu_) + 0.5) - std::log(double(k + 1));
                weights_ /= weights_.sum();
                muEff_ = 1.0 / weights_.squaredNorm();
                cs_ = (muEff_ + 2.0) / (d + muEff_ + 5.0);
                ds_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((muEff_ - 1.0) / (d + 1.0)) - 1.0) + cs_;
                cc_ = (4.0 + muEff_ / d) / (d + 4.0 + 2.0 * muEff_ / d);
                c1_ = 2.0 / ((d + 1.3) * (d + 1.3) + muEff_);
                cmu_ = std::min(1.0 - c1_, 2.0 * (muEff_ - 2.0 + 1.0 / muEff_) / ((d + 2.0) * (d + 2.0) + muEff_));
                chiN_ = std::sqrt(d) * (1.0 - 1.0 / (4.0 * d) + 1.0 / (21.0 * d * d));

                mean_.resize(n);
                double widest = 0.0;
                for (Eigen::Index j = 0; j < n; ++j)
                {
                    mean_[j] = 0.5 * (bounds.lower[std::size_t(j)] + bounds.upper[std::size_t(j)]);
                    widest = std::max(widest, bounds.upper[std::size_t(j)] - bounds.lower[std::size_t(j)]);
                }
                const double scale = widest > 0.0 ? widest : 1.0; // a point box: sigma is irrelevant
                sigma_ = scale / 4.0;
                sigmaMin_ = 1e-12 * scale;
                sigmaMax_ = 1e12 * scale;
                ps_ = pc_ = Eigen::VectorXd::Zero(n);
                C_ = B_ = BD_ = Eigen::MatrixXd::Identity(n, n);
            }

            /** One update from the population sorted best first and the z vectors of its slots. */
            void update(const de::Population &sorted, const std::vector<Eigen::VectorXd> &z)
            {
                const Eigen::Index n = mean_.size();
                Eigen::VectorXd zmean = Eigen::VectorXd::Zero(n);
                Eigen::VectorXd mean = Eigen::VectorXd::Zero(n);
                for (std::size_t k = 0; k < mu_; ++k)
                {
                    zmean += weights_[Eigen::Index(k)] * z[k];
                    mean += weights_[Eigen::Index(k)] * asVector(sorted.x[k]);
                }
                const Eigen::VectorXd oldMean = mean_;
                mean_ = mean;
                ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * muEff_) * (B_ * zmean);
                pc_ = (1.0 - cc_) * pc_ + std::sqrt(cc_ * (2.0 - cc_) * muEff_) * (mean_ - oldMean) / sigma_;
                Eigen::MatrixXd rankMu = Eigen::MatrixXd::Zero(n, n);
                for (std::size_t k = 0; k < mu_; ++k)
                {
                    const Eigen::VectorXd y = (asVector(sorted.x[k]) - oldMean) / sigma_;
                    rankMu += weights_[Eigen::Index(k)] * y * y.transpose();
                }
                C_ = (1.0 - c1_ - cmu_) * C_ + c1_ * pc_ * pc_.transpose() + cmu_ * rankMu;
                sigma_ = std::clamp(sigma_ * std::exp((ps_.norm() / chiN_ - 1.0) * cs_ / ds_), sigmaMin_, sigmaMax_);
                decompose();
            }

            /** sigma B D z. */
            de::Point step(const Eigen::VectorXd &z) const
            {
                const Eigen::VectorXd s = sigma_ * (BD_ * z);
                return {s.data(), s.data() + s.size()};
            }

            const Eigen::VectorXd &mean() const
            {
                return mean_;
            }

        private:
            /** C = B diag(lambda) B^T with the reference code's repair of non-positive or
                ill-conditioned spectra. */
            void decompose()
            {
                const Eigen::Index n = C_.rows();
                C_ = 0.5 * (C_ + C_.transpose());
                Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C_);
                B_ = eigen.eigenvectors();
                Eigen::VectorXd lambda = eigen.eigenvalues();
                if (lambda.minCoeff() <= 0.0)
                {
                    lambda = lambda.cwiseMax(0.0);
                    const double add = 1e-14 * lambda.maxCoeff();
                    C_ += add * Eigen::MatrixXd::Identity(n, n);
                    lambda.array() += add;
                }
                if (lambda.maxCoeff() > 1e14 * lambda.minCoeff())
                {
                    const double add = 1e-14 * lambda.maxCoeff() - lambda.minCoeff();
                    C_ += add * Eigen::MatrixXd::Identity(n, n);
                    lambda.array() += add;
                }
                BD_ = B_ * lambda.cwiseSqrt().asDiagonal();
            }

            std::size_t mu_;
            Eigen::VectorXd weights_;
            double muEff_, cs_, ds_, cc_, c1_, cmu_, chiN_;
            Eigen::VectorXd mean_, ps_, pc_;
            Eigen::MatrixXd C_, B_, BD_;
            double sigma_, sigmaMin_, sigmaMax_;
        };

        Eigen::VectorXd standardNormal(Eigen::Index n, Rng &rng)
        {
            Eigen::VectorXd z(n);
            for (Eigen::Index j = 0; j < n; ++j)
                z[j] = rng.normal();
            return z;
        }
    } // namespace

    double dcmaeaMixingWeight(std::size_t evaluations, std::size_t budget)
    {
        return 0.5 * (1.0 + std::min(1.0, static_cast<double>(evaluations) / static_cast<double>(budget)));
    }

    de::Point dcmaeaMutant(double P, std::span<const double> mean, std::span<const double> x, std::span<const double> a,
                           std::span<const double> b, double F, std::span<const double> step)
    {
        de::Point v(x.size());
        for (std::size_t j = 0; j < v.size(); ++j)
            v[j] = (1.0 - P) * mean[j] + P * x[j] + P * F * (a[j] - b[j]) + (1.0 - P) * step[j];
        return v;
    }

    ParamSet Dcmaea::parameters()
    {
        ParamSet p("dcmaea");
        // F is drawn per target, so no F parameter.
        de::Settings::declare(p, 3, "r1, r2 and the target must be distinct",
                              {"", "mean of the per-target crossover rates CR_i ~ N(CR, 0.1)"});
        return p;
    }

    Dcmaea::Dcmaea(const ParamSet &params)
      : Optimizer(params)
      , settings_(params)
    {
    }

    void Dcmaea::search(ObservedProblem &problem, Rng &rng) const
    {
        de::requireFiniteBox(problem, name());
        const Bounds &bounds = problem.bounds();
        const auto n = static_cast<Eigen::Index>(bounds.dimension());
        CmaModel model(bounds, settings_.np);
        de::Population pop = de::randomPopulation(problem, rng, settings_.np);
        std::vector<Eigen::VectorXd> z;
        for (std::size_t i = 0; i < settings_.np; ++i)
            z.push_back(standardNormal(n, rng));
        de::permute(z, de::sortByCost(pop));

        while (!problem.exhausted())
        {
            model.update(pop, z);
            const double P = dcmaeaMixingWeight(problem.evaluations(), problem.budget());
            const Eigen::VectorXd &m = model.mean();
            const std::span<const double> mean(m.data(), static_cast<std::size_t>(m.size()));
            std::vector<Eigen::VectorXd> trialZ(settings_.np);
            de::evolveGeneration(problem, pop, settings_.acceptance,
                                 [&](std::size_t i)
                                 {
                                     const double F = rng.uniform(0.5, 1.0);
                                     const double cr = std::clamp(rng.normal(settings_.cr, 0.1), 0.0, 1.0);
                                     const auto [r1, r2] =
                                         de::drawDistinct<2>([&] { return rng.index(settings_.np); }, {i});
                                     trialZ[i] = standardNormal(n, rng);
                                     return de::makeTrial(dcmaeaMutant(P, mean, pop.x[i], pop.x[r1], pop.x[r2], F,
                                                                       model.step(trialZ[i])),
                                                          pop.x[i], cr, bounds, settings_.repair, rng);
                                 });
            z = std::move(trialZ);
            de::permute(z, de::sortByCost(pop));
        }
    }
} // namespace junction::optimizers
